#pragma once
// From OMPL paths to the joint vectors the time parameterisation and the metrics work on.

#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_mgs
{
    /// Per dimension of copyToReals order: true for SO(2) angles. Accepts RealVector and SO(2) spaces and
    /// compounds of them (SE(2) included). Throws std::invalid_argument for any other space.
    std::vector<bool> wrappingDimensions(const ompl::base::StateSpace& space);

    /// The path's states as joint vectors (copyToReals order).
    std::vector<Eigen::VectorXd> jointWaypoints(const ompl::base::StateSpace& space,
                                                const ompl::geometric::PathGeometric& path);
}  // namespace ompl_mgs
