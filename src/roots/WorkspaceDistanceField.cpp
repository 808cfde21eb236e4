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
    // Reached cells keep their BFS depth; the others get the fewest steps from a reached cell through
    // unreached ones (min over a neighbour's value + 1, any neighbour). Dial's algorithm over the unreached
    // cells only, seeded by those next to a reached cell: the same values as a Dial seeded by every reached
    // cell, without visiting the reached ones again.
    steps_ = depth;
    const std::vector<Eigen::Vector3i>& offsets = attractors.neighbourOffsets();
    const std::vector<std::ptrdiff_t>& linear = attractors.linearNeighbourOffsets();
    // Visits the in-grid neighbours of cell at c: fn(neighbour index).
    const auto forEachNeighbour = [&](std::size_t cell, const Eigen::Vector3i& c, auto&& fn)
    {
        const bool away = attractors.interior(c);
        for (std::size_t k = 0; k < offsets.size(); ++k)
            if (away || attractors.inside(c + offsets[k]))
                fn(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + linear[k]));
    };
    std::vector<std::vector<std::int32_t>> buckets;
    const auto push = [&](std::size_t cell, std::int32_t value)
    {
        steps_[cell] = value;
        if (buckets.size() <= static_cast<std::size_t>(value))
            buckets.resize(static_cast<std::size_t>(value) + 1);
        buckets[static_cast<std::size_t>(value)].push_back(static_cast<std::int32_t>(cell));
    };
    std::size_t visited = 0;
    for (std::size_t i = 0; i < depth.size(); ++i)
    {
        if (depth[i] != WorkspaceAttractors::UNREACHED)
            continue;
        if (stop && ++visited % WorkspaceAttractors::STOP_CHECK_PERIOD == 0 && stop())
            return;
        std::int32_t best = unset;
        forEachNeighbour(i, attractors.coordinates(i),
                         [&](std::size_t n)
                         {
                             if (depth[n] != WorkspaceAttractors::UNREACHED)
                                 best = std::min(best, depth[n] + 1);
                         });
        if (best != unset)
            push(i, best);
        else
            steps_[i] = unset;
    }
    for (std::size_t value = 0; value < buckets.size(); ++value)
    {
        for (std::size_t k = 0; k < buckets[value].size(); ++k)
        {
            if (stop && ++visited % WorkspaceAttractors::STOP_CHECK_PERIOD == 0 && stop())
                return;
            const std::size_t cell = static_cast<std::size_t>(buckets[value][k]);
            if (steps_[cell] != static_cast<std::int32_t>(value))
                continue;  // stale entry
            const auto candidate = static_cast<std::int32_t>(value) + 1;
            forEachNeighbour(cell, attractors.coordinates(cell),
                             [&](std::size_t n)
                             {
                                 if (depth[n] == WorkspaceAttractors::UNREACHED && steps_[n] > candidate)
                                     push(n, candidate);
                             });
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
