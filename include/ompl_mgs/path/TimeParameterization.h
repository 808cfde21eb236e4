#pragma once
// Time parameterisation used for every planner alike before the path cost is measured: each segment of the
// (shortcut) path is traversed rest to rest with a trapezoidal profile of the segment parameter, its bounds
// set by the joint that is most constrained on that segment (velocity and acceleration limits divided by that
// joint's displacement). All joints are synchronised and the motion follows the checked straight segment.
// Stopping at every waypoint is conservative (durations are upper bounds of what a blending parameteriser
// gets) but exact, deterministic and identical for every planner, which is what a comparison needs.

#include <ompl_mgs/path/Trajectory.h>

#include <Eigen/Core>
#include <vector>

namespace ompl_mgs
{
    /// Per-joint bounds used by the time parameterisation.
    struct JointLimits
    {
        Eigen::VectorXd velocity;      ///< rad/s or m/s, every entry > 0
        Eigen::VectorXd acceleration;  ///< rad/s^2 or m/s^2, every entry > 0
        std::vector<bool> wraps;       ///< true for joints whose value is an angle on the circle (SO(2))

        unsigned int dimension() const { return static_cast<unsigned int>(velocity.size()); }
    };

    /// The shortest displacement from a to b; for wrapping joints the angle difference in [-pi, pi].
    Eigen::VectorXd jointDisplacement(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                      const std::vector<bool>& wraps);

    /// Time-parameterises the polyline through waypoints (at least one). Throws std::invalid_argument when
    /// dimensions disagree or a limit is not finite and positive.
    Trajectory parameterizeTrapezoidal(const std::vector<Eigen::VectorXd>& waypoints,
                                       const JointLimits& limits);
}  // namespace ompl_mgs
