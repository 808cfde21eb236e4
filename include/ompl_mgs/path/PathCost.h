#pragma once
// The paper's path cost, cost = L + 0.1 V + 0.01 A, measured the same way for every planner:
//   L  joint-space length of the (shortcut) path: sum over segments of the Euclidean norm of the joint
//      displacement (angles of wrapping joints by their shortest difference);
//   V  sum over samples t_k = k dt (k = 0..K, K = ceil(T / dt), the last sample clamped to the duration T)
//      of the Euclidean norm of the joint velocity of the time-parameterised trajectory;
//   A  the same sum of the Euclidean norm of the joint acceleration.
// V and A are sums, not integrals: the integral of |q'| dt would equal L again for a path-following
// trajectory.

#include <ompl_mgs/path/Trajectory.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_mgs
{
    struct PathCostWeights
    {
        double length{1.0};
        double velocity{0.1};
        double acceleration{0.01};
    };

    struct PathCost
    {
        double length{0.0};        ///< L
        double velocity{0.0};      ///< V
        double acceleration{0.0};  ///< A
        double total{0.0};         ///< weighted sum
    };

    /// L: the joint-space length of the polyline through waypoints.
    double jointPathLength(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<bool>& wraps);

    /// L, V, A and their weighted sum for a trajectory made by parameterizeTrapezoidal (L from its segments,
    /// which hold the shortest displacements, so it equals jointPathLength of the waypoints).
    /// dt must be positive (std::invalid_argument otherwise).
    PathCost computePathCost(const Trajectory& trajectory, double dt,
                             const PathCostWeights& weights = PathCostWeights());
}  // namespace ompl_mgs
