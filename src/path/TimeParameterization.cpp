#include <ompl_mgs/path/TimeParameterization.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_mgs
{
    Eigen::VectorXd jointDisplacement(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                      const std::vector<bool>& wraps)
    {
        Eigen::VectorXd d = b - a;
        for (Eigen::Index j = 0; j < d.size(); ++j)
            if (wraps[static_cast<std::size_t>(j)])
                d[j] = std::remainder(d[j], 2.0 * M_PI);
        return d;
    }

    Trajectory parameterizeTrapezoidal(const std::vector<Eigen::VectorXd>& waypoints,
                                       const JointLimits& limits)
    {
        const unsigned int n = limits.dimension();
        if (limits.acceleration.size() != limits.velocity.size() || limits.wraps.size() != n)
            throw std::invalid_argument("parameterizeTrapezoidal: limits of different sizes");
        for (unsigned int j = 0; j < n; ++j)
            if (!(limits.velocity[j] > 0.0) || !(limits.acceleration[j] > 0.0) ||
                !std::isfinite(limits.velocity[j]) || !std::isfinite(limits.acceleration[j]))
                throw std::invalid_argument("parameterizeTrapezoidal: limits of joint " + std::to_string(j) +
                                            " must be finite and positive");
        if (waypoints.empty())
            throw std::invalid_argument("parameterizeTrapezoidal: no waypoint");
        for (const Eigen::VectorXd& w : waypoints)
            if (w.size() != static_cast<Eigen::Index>(n))
                throw std::invalid_argument(
                    "parameterizeTrapezoidal: waypoint dimension differs from the limits'");

        Trajectory trajectory(n, limits.wraps);
        for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
        {
            const Eigen::VectorXd delta = jointDisplacement(waypoints[i], waypoints[i + 1], limits.wraps);
            // Bounds of the segment parameter s in [0, 1]: joint j moves delta_j * s, so s' <= v_j /
            // |delta_j|.
            double sVelocity = std::numeric_limits<double>::infinity();
            double sAcceleration = std::numeric_limits<double>::infinity();
            for (unsigned int j = 0; j < n; ++j)
            {
                const double moved = std::abs(delta[j]);
                if (moved == 0.0)
                    continue;
                sVelocity = std::min(sVelocity, limits.velocity[j] / moved);
                sAcceleration = std::min(sAcceleration, limits.acceleration[j] / moved);
            }
            if (!std::isfinite(sVelocity))
                continue;  // a repeated waypoint takes no time
            trajectory.appendSegment(waypoints[i], delta, TrapezoidalProfile(1.0, sVelocity, sAcceleration));
        }
        if (trajectory.segments().empty())
        {
            // A path that never moves still samples to its one configuration.
            trajectory.appendSegment(waypoints.front(), Eigen::VectorXd::Zero(n), TrapezoidalProfile());
        }
        return trajectory;
    }
}  // namespace ompl_mgs
