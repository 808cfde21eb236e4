#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>

#include <algorithm>
#include <limits>
#include <string>

namespace
{
    std::int64_t squaredDistance(const Eigen::Vector3i& a, const Eigen::Vector3i& b)
    {
        const Eigen::Matrix<std::int64_t, 3, 1> d = (a - b).cast<std::int64_t>();
        return d.squaredNorm();
    }
}  // namespace

ompl_mgs::WorkspaceAttractors::WorkspaceAttractors(const OccupancyGrid3D& grid)
{
    initialise(grid.size(), grid.occupancy(), false);
}

ompl_mgs::WorkspaceAttractors::WorkspaceAttractors(const OccupancyGrid2D& grid)
{
    initialise(Eigen::Vector3i(grid.size().x(), grid.size().y(), 1), grid.occupancy(), true);
}

void ompl_mgs::WorkspaceAttractors::initialise(const Eigen::Vector3i& size,
                                               const std::vector<std::uint8_t>& occupancy, bool planar)
{
    size_ = size;
    occupied_ = occupancy;
    // Faces (one non-zero component), then edges (two), then corners (three); each group by (dz, dy, dx).
    for (int nonZero = 1; nonZero <= 3; ++nonZero)
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (planar && dz != 0)
                        continue;
                    if ((dx != 0) + (dy != 0) + (dz != 0) == nonZero)
                    {
                        offsets_.emplace_back(dx, dy, dz);
                        linearOffsets_.push_back(dx + static_cast<std::ptrdiff_t>(size.x()) *
                                                          (dy + static_cast<std::ptrdiff_t>(size.y()) * dz));
                    }
                }
}

Eigen::Vector3i ompl_mgs::WorkspaceAttractors::coordinates(std::size_t cell) const
{
    const std::size_t nx = static_cast<std::size_t>(size_.x());
    const std::size_t ny = static_cast<std::size_t>(size_.y());
    return Eigen::Vector3i(static_cast<int>(cell % nx), static_cast<int>((cell / nx) % ny),
                           static_cast<int>(cell / (nx * ny)));
}

std::size_t ompl_mgs::WorkspaceAttractors::greedyNeighbour(std::size_t cell, int wantedDepth,
                                                           std::size_t target, std::size_t preferred) const
{
    return greedyNeighbour(cell, coordinates(cell), wantedDepth, coordinates(target), preferred);
}

std::size_t ompl_mgs::WorkspaceAttractors::greedyNeighbour(std::size_t cell, const Eigen::Vector3i& c,
                                                           int wantedDepth, const Eigen::Vector3i& t,
                                                           std::size_t preferred) const
{
    std::size_t best = cellCount();
    std::int64_t bestDistance = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = 0; k < offsets_.size(); ++k)
    {
        const Eigen::Vector3i n = c + offsets_[k];
        if (!inside(n))
            continue;
        const std::size_t ni =
            static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + linearOffsets_[k]);
        if (depth_[ni] == UNREACHED || depth_[ni] > wantedDepth)
            continue;
        const std::int64_t d = squaredDistance(n, t);
        // Strictly nearer wins; the preferred cell also wins a tie; otherwise the first in order stays.
        if (d < bestDistance || (d == bestDistance && ni == preferred))
        {
            best = ni;
            bestDistance = d;
        }
    }
    return best;
}

bool ompl_mgs::WorkspaceAttractors::hasNearerPredecessor(std::size_t cell, const Eigen::Vector3i& c,
                                                         int maxDepth, const Eigen::Vector3i& t,
                                                         std::int64_t bound) const
{
    const std::int64_t cx = c.x() - t.x(), cy = c.y() - t.y(), cz = c.z() - t.z();
    for (std::size_t k = 0; k < offsets_.size(); ++k)
    {
        const Eigen::Vector3i& o = offsets_[k];
        if (static_cast<unsigned>(c.x() + o.x()) >= static_cast<unsigned>(size_.x()) ||
            static_cast<unsigned>(c.y() + o.y()) >= static_cast<unsigned>(size_.y()) ||
            static_cast<unsigned>(c.z() + o.z()) >= static_cast<unsigned>(size_.z()))
            continue;
        const std::int32_t d =
            depth_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + linearOffsets_[k])];
        if (d == UNREACHED || d > maxDepth)
            continue;
        const std::int64_t dx = cx + o.x(), dy = cy + o.y(), dz = cz + o.z();
        if (dx * dx + dy * dy + dz * dz < bound)
            return true;
    }
    return false;
}

bool ompl_mgs::WorkspaceAttractors::computeBackward(std::size_t goalCell, const std::function<bool()>& stop,
                                                    bool withAttractors)
{
    computed_ = false;
    attractorsComputed_ = false;
    if (goalCell >= cellCount())
        throw InputError("WorkspaceAttractors: goal cell",
                         std::to_string(goalCell) + " is outside the grid of " + std::to_string(cellCount()));
    goal_ = nearestFreeCell(goalCell);
    depth_.assign(cellCount(), UNREACHED);
    parent_.assign(cellCount(), -1);
    attractor_.clear();
    backward_.clear();

    // FIFO queue as a vector read from the front: every cell enters at most once. It is kept: its order is
    // the discovery order the attractors are computed in.
    // Sized once: a 2 cm grid has about a million cells, and growing the queue by doubling costs more
    // than the search itself.
    order_.clear();
    order_.reserve(cellCount());
    // Occupied or already discovered, one byte per cell: the inner loop reads one small array.
    std::vector<std::uint8_t> closed = occupied_;
    closed[goal_] = 1;
    depth_[goal_] = 0;
    parent_[goal_] = static_cast<std::int32_t>(goal_);
    order_.push_back(static_cast<std::int32_t>(goal_));
    for (std::size_t head = 0; head < order_.size(); ++head)
    {
        if (stop && head % STOP_CHECK_PERIOD == 0 && stop())
            return false;
        const std::size_t w = static_cast<std::size_t>(order_[head]);
        const int wDepth = depth_[w];
        const Eigen::Vector3i wc = coordinates(w);
        const bool away = interior(wc);
        for (std::size_t k = 0; k < offsets_.size(); ++k)
        {
            if (!away && !inside(wc + offsets_[k]))
                continue;
            const std::size_t n =
                static_cast<std::size_t>(static_cast<std::ptrdiff_t>(w) + linearOffsets_[k]);
            // With uniform cost a reached cell can never be improved: only first discoveries matter.
            if (closed[n] != 0)
                continue;
            closed[n] = 1;
            depth_[n] = wDepth + 1;
            parent_[n] = static_cast<std::int32_t>(w);
            order_.push_back(static_cast<std::int32_t>(n));
        }
    }
    computed_ = true;
    return !withAttractors || computeAttractors(stop);
}

bool ompl_mgs::WorkspaceAttractors::computeAttractors(const std::function<bool()>& stop)
{
    if (!computed_)
        throw InputError("WorkspaceAttractors", "computeBackward() must run before the attractors");
    if (attractorsComputed_)
        return true;
    attractor_.assign(cellCount(), -1);
    attractor_[goal_] = static_cast<std::int32_t>(goal_);
    backward_.clear();
    std::vector<std::uint8_t> isAttractor(cellCount(), 0);
    // In discovery order each parent's attractor is final before its children's. Every cell of depth <= d
    // is discovered before any cell of depth d is expanded, so the depths read now are the ones the BFS
    // had when it discovered the cell: the answer is the BFS's own.
    for (std::size_t i = 1; i < order_.size(); ++i)
    {
        if (stop && (i - 1) % STOP_CHECK_PERIOD == 0 && stop())
            return false;  // nothing half-made is used: a later call starts again
        const std::size_t n = static_cast<std::size_t>(order_[i]);
        const std::size_t w = static_cast<std::size_t>(parent_[n]);
        const std::size_t a = static_cast<std::size_t>(attractor_[w]);
        const Eigen::Vector3i wc = coordinates(w);
        const Eigen::Vector3i ac = coordinates(a);
        // The greedy predecessor differs from w exactly when some predecessor is strictly nearer to a than w
        // (w wins ties), so the first such one settles it.
        if (hasNearerPredecessor(n, coordinates(n), depth_[w], ac, squaredDistance(wc, ac)))
        {
            attractor_[n] = static_cast<std::int32_t>(w);
            if (isAttractor[w] == 0)
            {
                isAttractor[w] = 1;
                backward_.push_back(w);
            }
        }
        else
            attractor_[n] = static_cast<std::int32_t>(a);
    }
    attractorsComputed_ = true;
    return true;
}

std::vector<std::size_t> ompl_mgs::WorkspaceAttractors::rollout(std::size_t startCell) const
{
    if (startCell >= cellCount())
        throw InputError(
            "WorkspaceAttractors: start cell",
            std::to_string(startCell) + " is outside the grid of " + std::to_string(cellCount()));
    requireAttractors();
    std::size_t current = nearestReachedCell(startCell);
    std::vector<std::size_t> path{current};
    while (depth_[current] > 0)
    {
        // Every reached cell at depth d > 0 has a neighbour at depth d - 1 (its BFS parent).
        current = greedyNeighbour(current, depth_[current] - 1, static_cast<std::size_t>(attractor_[current]),
                                  cellCount());
        path.push_back(current);
    }
    return path;
}

std::vector<std::size_t> ompl_mgs::WorkspaceAttractors::forwardAttractors(std::size_t startCell) const
{
    std::vector<std::size_t> result;
    for (std::size_t cell : rollout(startCell))
    {
        const std::size_t a = attractorOf(cell);
        if (std::find(result.begin(), result.end(), a) == result.end())
            result.push_back(a);
    }
    return result;
}

std::size_t ompl_mgs::WorkspaceAttractors::nearestCell(std::size_t cell, bool wantReached) const
{
    const Eigen::Vector3i c = coordinates(cell);
    std::size_t best = cellCount();
    std::int64_t bestDistance = std::numeric_limits<std::int64_t>::max();
    std::size_t i = 0;  // cells in index order: x fastest, so ties keep the lowest index
    for (int z = 0; z < size_.z(); ++z)
        for (int y = 0; y < size_.y(); ++y)
        {
            const std::int64_t dz = z - c.z(), dy = y - c.y();
            const std::int64_t base = dz * dz + dy * dy;
            for (int x = 0; x < size_.x(); ++x, ++i)
            {
                const bool ok = wantReached ? depth_[i] != UNREACHED : occupied_[i] == 0;
                if (!ok)
                    continue;
                const std::int64_t dx = x - c.x();
                const std::int64_t d = base + dx * dx;
                if (d < bestDistance)
                {
                    best = i;
                    bestDistance = d;
                }
            }
        }
    return best;
}

std::size_t ompl_mgs::WorkspaceAttractors::nearestFreeCell(std::size_t cell) const
{
    if (occupied_[cell] == 0)
        return cell;
    const std::size_t best = nearestCell(cell, false);
    if (best == cellCount())
        throw InputError("WorkspaceAttractors: occupancy", "every cell of the grid is occupied");
    return best;
}

std::size_t ompl_mgs::WorkspaceAttractors::nearestReachedCell(std::size_t cell) const
{
    if (!computed_)
        throw InputError("WorkspaceAttractors", "computeBackward() must run before the forward rollout");
    if (depth_[cell] != UNREACHED)
        return cell;
    return nearestCell(cell, true);  // the goal cell is always reached
}

void ompl_mgs::WorkspaceAttractors::requireAttractors() const
{
    if (!attractorsComputed_)
        throw InputError("WorkspaceAttractors",
                         computed_ ? "the attractors were not computed (computeAttractors())"
                                   : "computeBackward() must run before the forward rollout");
}
