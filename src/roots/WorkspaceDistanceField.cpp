#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/WorkspaceDistanceField.h>

#include <algorithm>
#include <cmath>
#include <limits>

ompl_mgs::WorkspaceDistanceField::WorkspaceDistanceField(const OccupancyGrid3D& grid,
                                                         const WorkspaceAttractors& attractors,
                                                         const std::function<bool()>& stop)
    : lower_(grid.lower()), resolution_(grid.resolution()), size_(grid.size())
{
    if (!attractors.computed() || attractors.cellCount() != grid.cellCount() ||
        attractors.depths().size() != grid.cellCount())
        throw InputError("WorkspaceDistanceField",
                         "the attractor field does not belong to this grid or has not run");
    const std::vector<std::int32_t>& depth = attractors.depths();
    const std::int32_t unset = std::numeric_limits<std::int32_t>::max();
    steps_.assign(depth.size(), unset);
    // Dial's algorithm: buckets by value; reached cells keep their BFS depth, the others get
    // min(neighbour + 1) over any neighbour, occupied or not.
    std::int32_t maxDepth = 0;
    for (std::int32_t d : depth)
        maxDepth = std::max(maxDepth, d);
    std::vector<std::vector<std::int32_t>> buckets(static_cast<std::size_t>(maxDepth) + 1);
    for (std::size_t i = 0; i < depth.size(); ++i)
        if (depth[i] != WorkspaceAttractors::UNREACHED)
        {
            steps_[i] = depth[i];
            buckets[static_cast<std::size_t>(depth[i])].push_back(static_cast<std::int32_t>(i));
        }
    std::size_t visited = 0;
    for (std::size_t value = 0; value < buckets.size(); ++value)
    {
        for (std::size_t k = 0; k < buckets[value].size(); ++k)
        {
            if (stop && ++visited % WorkspaceAttractors::STOP_CHECK_PERIOD == 0 && stop())
                return;
            const std::size_t cell = static_cast<std::size_t>(buckets[value][k]);
            if (steps_[cell] != static_cast<std::int32_t>(value))
                continue;  // stale entry
            const Eigen::Vector3i c = attractors.coordinates(cell);
            for (const Eigen::Vector3i& offset : attractors.neighbourOffsets())
            {
                const Eigen::Vector3i n = c + offset;
                if ((n.array() < 0).any() || (n.array() >= size_.array()).any())
                    continue;
                const std::size_t ni = attractors.index(n);
                const std::int32_t candidate = static_cast<std::int32_t>(value) + 1;
                if (depth[ni] != WorkspaceAttractors::UNREACHED || steps_[ni] <= candidate)
                    continue;
                steps_[ni] = candidate;
                if (buckets.size() <= static_cast<std::size_t>(candidate))
                    buckets.resize(static_cast<std::size_t>(candidate) + 1);
                buckets[static_cast<std::size_t>(candidate)].push_back(static_cast<std::int32_t>(ni));
            }
        }
        std::vector<std::int32_t>().swap(buckets[value]);  // done with it
    }
    complete_ = true;
}

double ompl_mgs::WorkspaceDistanceField::distance(const Eigen::Vector3d& p) const
{
    Eigen::Vector3i c;
    double outside = 0.0;
    for (int d = 0; d < 3; ++d)
    {
        const double scaled = (p[d] - lower_[d]) / resolution_;
        const double clamped = std::min(std::max(scaled, 0.0), static_cast<double>(size_[d]) - 1e-9);
        const double excess = (scaled - clamped) * resolution_;
        outside += excess * excess;
        c[d] = static_cast<int>(clamped);
    }
    const std::size_t index = static_cast<std::size_t>(c.x()) +
                              static_cast<std::size_t>(size_.x()) *
                                  (static_cast<std::size_t>(c.y()) +
                                   static_cast<std::size_t>(size_.y()) * static_cast<std::size_t>(c.z()));
    return static_cast<double>(steps_[index]) * resolution_ + std::sqrt(outside);
}
