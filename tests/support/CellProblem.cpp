#include "support/CellProblem.h"

#include <ompl/base/goals/GoalState.h>

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace test
    {
        std::shared_ptr<ob::RealVectorStateSpace> cellSpace(const std::vector<int>& sizes)
        {
            const auto dims = static_cast<unsigned int>(sizes.size());
            auto space = std::make_shared<ob::RealVectorStateSpace>(dims);
            ob::RealVectorBounds bounds(dims);
            for (unsigned int i = 0; i < dims; ++i)
            {
                bounds.setLow(i, -0.5);
                bounds.setHigh(i, sizes[i] - 0.5);
            }
            space->setBounds(bounds);
            return space;
        }

        ob::ProblemDefinitionPtr cellProblemDefinition(const ob::SpaceInformationPtr& si, const Cell& start,
                                                       const Cell& goal)
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State* s = cellState(si, start);
            ob::State* g = cellState(si, goal);
            pdef->addStartState(s);
            pdef->setGoalState(g, 1e-9);
            si->freeState(s);
            si->freeState(g);
            return pdef;
        }
    }  // namespace test
}  // namespace ompl_mgs
