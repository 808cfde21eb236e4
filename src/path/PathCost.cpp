#include <ompl_mgs/path/PathCost.h>
#include <ompl_mgs/path/TimeParameterization.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mgs
{
    double jointPathLength(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<bool>& wraps)
    {
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
            length += jointDisplacement(waypoints[i], waypoints[i + 1], wraps).norm();
        return length;
    }

    PathCost computePathCost(const Trajectory& trajectory, double dt, const PathCostWeights& weights)
    {
        if (!(dt > 0.0) || !std::isfinite(dt))
            throw std::invalid_argument("computePathCost: the sampling step dt must be positive");
        PathCost cost;
        for (const Trajectory::Segment& s : trajectory.segments())
            cost.length += s.delta.norm();

        const double duration = trajectory.duration();
        // The small tolerance keeps a duration that is a multiple of dt from producing a duplicate last
        // sample.
        const long steps = duration > 0.0 ? static_cast<long>(std::ceil(duration / dt - 1e-9)) : 0;
        Eigen::VectorXd q(trajectory.dimension()), qd(trajectory.dimension()), qdd(trajectory.dimension());
        for (long k = 0; k <= steps; ++k)
        {
            const double t = std::min(static_cast<double>(k) * dt, duration);
            trajectory.sample(t, q, qd, qdd);
            cost.velocity += qd.norm();
            cost.acceleration += qdd.norm();
        }
        cost.total = weights.length * cost.length + weights.velocity * cost.velocity +
                     weights.acceleration * cost.acceleration;
        return cost;
    }
}  // namespace ompl_mgs
