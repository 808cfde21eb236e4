#pragma once
// The set-up every planner gets from mgs_plan and mgs_benchmark alike, so that a query planned through either
// program is the same problem:
//  - the motion checks of the query's space (applyValidSegmentCountFactor): 1-degree checks (ProblemContext)
//    in segments K times longer, K = 8 by default. OMPL's BiTRRT connects its trees only closer than 10
//    segments, which at 1 degree it never is in 7 dimensions (mgs_plan solved 6 of 70 Panda problems with
//    BiTRRT before it had this); RRTConnect's and PRM's default ranges scale with the segment too;
//  - the planner (makeRobotPlanner): made by the registry, configured for the robot and scene
//    (RobotPlannerSetup.h), then given its parameters, parsed strictly (PlannerParameters.h).

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/setup/RobotPlannerSetup.h>
#include <ompl_mgs/setup/SegmentFactor.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    /// Projections a space had before applyValidSegmentCountFactor set it up again. OMPL 1.5 keeps their
    /// parameters in the space's parameter set, so they must outlive the space: declare this before the
    /// contexts whose spaces it serves.
    using ReplacedProjections = std::vector<ompl::base::ProjectionEvaluatorPtr>;

    /// Checks context's motions in `factor` times longer segments with `factor` sub-steps each (OMPL's
    /// setValidSegmentCountFactor): the same states are checked, the segment length planners scale with grows
    /// K times. factor 1 leaves the space as it is. @throws InputError(where, ...) for 0 or more than
    /// MAX_VALID_SEGMENT_COUNT_FACTOR
    void applyValidSegmentCountFactor(const ProblemContext& context, unsigned int factor,
                                      ReplacedProjections& replaced, const std::string& where);

    /// registry's planner `name` on si, configured for context's robot and scene when context is given, then
    /// given params (KEY, VALUE) in order through setPlannerParameter, whose messages start with
    /// paramWhere(KEY, VALUE) (the option or the configuration field the value came from).
    /// @throws InputError for an unknown planner, end-effector link or parameter, or a value that does not
    /// fit
    ompl::base::PlannerPtr makeRobotPlanner(
        const PlannerRegistry& registry, const std::string& name, const ompl::base::SpaceInformationPtr& si,
        const ProblemContext* context, const RobotPlannerOptions& options,
        const std::vector<std::pair<std::string, std::string>>& params,
        const std::function<std::string(const std::string& key, const std::string& value)>& paramWhere);
}  // namespace ompl_mgs
