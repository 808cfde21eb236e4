#include <ompl_mgs/scene/WorldDistanceGrid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mgs
{
    WorldDistanceGrid::WorldDistanceGrid(const CollisionWorld& world, const Eigen::Vector3d& workspaceLower,
                                         const Eigen::Vector3d& workspaceUpper, const Settings& settings)
        : workspaceLower_(workspaceLower), workspaceUpper_(workspaceUpper), band_(settings.band)
    {
        if (!(settings.band > 0.0) || !(settings.cell > 0.0) || settings.blockCells < 1 ||
            (settings.blockCells & (settings.blockCells - 1)) != 0)
            throw std::invalid_argument(
                "WorldDistanceGrid: band and cell must be positive, blockCells a power of 2");
        blockShift_ = 0;
        while ((1 << blockShift_) < settings.blockCells)
            ++blockShift_;
        quantum_ = band_ / 255.0;
        for (std::size_t i = 0; i < world.bodyCount(); ++i)
        {
            obstacles_.emplace_back(world.object(i));
            everyObstacle_.push_back(static_cast<int>(i));
        }

        // The grid spans the obstacles grown by the band, within the workspace.
        Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d upper = -lower;
        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(band_);
        for (const ObstacleShape& o : obstacles_)
        {
            const Eigen::Vector3d lo = (o.lower() - grow).cwiseMax(workspaceLower_);
            const Eigen::Vector3d hi = (o.upper() + grow).cwiseMin(workspaceUpper_);
            if ((lo.array() < hi.array()).all())
            {
                lower = lower.cwiseMin(lo);
                upper = upper.cwiseMax(hi);
            }
        }
        if (!(lower.array() < upper.array()).all())
        {
            blockBegin_.assign(1, 0);
            return;  // no obstacle comes within the band of the workspace
        }
        const Eigen::Vector3d extent = upper - lower;
        cell_ = std::max(settings.cell, std::cbrt(extent.prod() / static_cast<double>(settings.maxCells)));
        inverseCell_ = 1.0 / cell_;
        origin_ = lower;
        for (int k = 0; k < 3; ++k)
        {
            size_[k] = std::max(1, static_cast<int>(std::ceil(extent[k] * inverseCell_)));
            blocks_[k] = (size_[k] + (1 << blockShift_) - 1) >> blockShift_;
        }
        cells_.assign(static_cast<std::size_t>(size_[0]) * size_[1] * size_[2], 255);

        // Cell values: exact distance at the centre minus half the diagonal (distances are 1-Lipschitz).
        const double halfDiagonal = 0.5 * std::sqrt(3.0) * cell_;
        const auto cellRange = [&](double from, double to, int axis, int& first, int& last)
        {
            first = std::clamp(static_cast<int>(std::floor((from - origin_[axis]) * inverseCell_)), 0,
                               size_[axis] - 1);
            last = std::clamp(static_cast<int>(std::floor((to - origin_[axis]) * inverseCell_)), 0,
                              size_[axis] - 1);
        };
        for (const ObstacleShape& o : obstacles_)
        {
            int first[3], last[3];
            for (int a = 0; a < 3; ++a)
                cellRange(o.lower()[a] - band_ - halfDiagonal, o.upper()[a] + band_ + halfDiagonal, a,
                          first[a], last[a]);
            for (int k = first[2]; k <= last[2]; ++k)
                for (int j = first[1]; j <= last[1]; ++j)
                    for (int i = first[0]; i <= last[0]; ++i)
                    {
                        const Eigen::Vector3d centre =
                            origin_ + cell_ * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
                        const double bound = o.distance(centre, band_ + halfDiagonal) - halfDiagonal;
                        if (bound >= band_)
                            continue;
                        const auto value = static_cast<std::uint8_t>(
                            bound <= 0.0 ? 0.0 : std::min(255.0, std::floor(bound / quantum_)));
                        std::uint8_t& cell =
                            cells_[(static_cast<std::size_t>(k) * size_[1] + j) * size_[0] + i];
                        cell = std::min(cell, value);
                    }
        }

        // Per block: the obstacles whose bounding box comes within the band of the block.
        const double blockSide = cell_ * (1 << blockShift_);
        blockBegin_.reserve(static_cast<std::size_t>(blocks_[0]) * blocks_[1] * blocks_[2] + 1);
        blockBegin_.push_back(0);
        for (int k = 0; k < blocks_[2]; ++k)
            for (int j = 0; j < blocks_[1]; ++j)
                for (int i = 0; i < blocks_[0]; ++i)
                {
                    const Eigen::Vector3d lo = origin_ + blockSide * Eigen::Vector3d(i, j, k);
                    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(blockSide);
                    for (std::size_t o = 0; o < obstacles_.size(); ++o)
                    {
                        const Eigen::Vector3d gap =
                            (obstacles_[o].lower() - hi).cwiseMax(lo - obstacles_[o].upper()).cwiseMax(0.0);
                        if (gap.norm() <= band_)
                            candidates_.push_back(static_cast<int>(o));
                    }
                    blockBegin_.push_back(static_cast<std::uint32_t>(candidates_.size()));
                }
    }
}  // namespace ompl_mgs
