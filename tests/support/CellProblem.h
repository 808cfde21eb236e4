#pragma once
// The OMPL set-up every grid test problem shares: a RealVectorStateSpace whose lattice points are the cells
// (axis i bounded by [-0.5, size_i - 0.5]) and a problem from a start cell to an exact goal cell.

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>
#include <vector>

#include "support/GridProblem.h"

namespace ompl_mgs
{
    namespace test
    {
        /// The space of a grid with sizes[i] cells along axis i (unit cells, cell (x, y, z) at that point).
        std::shared_ptr<ompl::base::RealVectorStateSpace> cellSpace(const std::vector<int>& sizes);

        /// A problem on si from the state of start to the exact state of goal (GoalState, threshold 1e-9).
        ompl::base::ProblemDefinitionPtr cellProblemDefinition(const ompl::base::SpaceInformationPtr& si,
                                                               const Cell& start, const Cell& goal);
    }  // namespace test
}  // namespace ompl_mgs
