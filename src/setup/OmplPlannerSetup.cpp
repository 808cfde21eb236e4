#include <ompl_mgs/InputError.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>
#include <ompl_mgs/setup/PlannerParameters.h>

#include <algorithm>

namespace ompl_mgs
{
    void applyValidSegmentCountFactor(const ProblemContext& context, unsigned int factor,
                                      ReplacedProjections& replaced, const std::string& where)
    {
        if (factor < 1 || factor > MAX_VALID_SEGMENT_COUNT_FACTOR)
            throw InputError(where, "must be a whole number in [1, " +
                                        std::to_string(MAX_VALID_SEGMENT_COUNT_FACTOR) + "], got " +
                                        std::to_string(factor));
        if (factor == 1)
            return;
        ompl::base::StateSpace& space = *context.si->getStateSpace();
        for (const auto& entry : space.getRegisteredProjections())
            replaced.push_back(entry.second);
        const double segment = space.getLongestValidSegmentLength() * factor;
        space.setLongestValidSegmentFraction(std::min(1.0, segment / space.getMaximumExtent()));
        space.setValidSegmentCountFactor(space.getValidSegmentCountFactor() * factor);
        space.setup();  // recomputes the segment length from the fraction
    }

    ompl::base::PlannerPtr makeRobotPlanner(
        const PlannerRegistry& registry, const std::string& name, const ompl::base::SpaceInformationPtr& si,
        const ProblemContext* context, const RobotPlannerOptions& options,
        const std::vector<std::pair<std::string, std::string>>& params,
        const std::function<std::string(const std::string& key, const std::string& value)>& paramWhere)
    {
        ompl::base::PlannerPtr planner = registry.create(name, si);
        if (context != nullptr)
            configurePlannerForRobot(*planner, *context, options);
        // After the robot set-up, so that the user's values (root_selection, ...) override what it chose.
        for (const auto& [key, value] : params)
            setPlannerParameter(*planner, key, value, paramWhere(key, value));
        return planner;
    }
}  // namespace ompl_mgs
