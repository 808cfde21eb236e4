#pragma once
// The obstacles of a collision world, pre-processed once per scene for the cover checker: each obstacle as
// an exact shape (ObstacleShape), and a grid over the workspace that gives, for any point, a lower bound on
// its distance to every obstacle (one memory access) and the few obstacles near its block of cells (for the
// exact distances that follow when the bound is not enough).
//
// Cell values: the exact distance from the cell's centre minus half the cell's diagonal, rounded down, so a
// lookup never overstates a distance. Values saturate at the band (default 0.25 m): an obstacle farther than
// the band from a block is not among its candidates. Immutable; lookups are const and allocate nothing.

#include <ompl_mgs/scene/CollisionWorld.h>
#include <ompl_mgs/scene/ObstacleShape.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    class WorldDistanceGrid
    {
      public:
        struct Settings
        {
            double band{0.25};               ///< metres; lower bounds saturate here
            double cell{0.02};               ///< finest cell side (metres)
            std::size_t maxCells{1u << 22};  ///< cells are made larger when the grid would need more
            int blockCells{8};               ///< cells per block side (candidate lists are per block)
        };

        /// What a point's lookup gives.
        struct Lookup
        {
            double lowerBound;  ///< on the distance to every obstacle, in [0, band]
            const int* first;   ///< the obstacles that may be within the band: [first, last)
            const int* last;
        };

        /// workspaceLower / workspaceUpper bound where robot geometry can be; a point outside gets lower
        /// bound 0 and every obstacle as a candidate (correct, only slow).
        WorldDistanceGrid(const CollisionWorld& world, const Eigen::Vector3d& workspaceLower,
                          const Eigen::Vector3d& workspaceUpper, const Settings& settings);
        WorldDistanceGrid(const CollisionWorld& world, const Eigen::Vector3d& workspaceLower,
                          const Eigen::Vector3d& workspaceUpper)
            : WorldDistanceGrid(world, workspaceLower, workspaceUpper, Settings())
        {
        }

        Lookup lookup(const Eigen::Vector3d& p) const
        {
            const Eigen::Vector3d g = (p - origin_) * inverseCell_;
            if (g.x() >= 0.0 && g.y() >= 0.0 && g.z() >= 0.0 && g.x() < size_[0] && g.y() < size_[1] &&
                g.z() < size_[2])
            {
                const int i = static_cast<int>(g.x()), j = static_cast<int>(g.y()),
                          k = static_cast<int>(g.z());
                const std::size_t cell = (static_cast<std::size_t>(k) * size_[1] + j) * size_[0] + i;
                const std::size_t block =
                    (static_cast<std::size_t>(k >> blockShift_) * blocks_[1] + (j >> blockShift_)) *
                        blocks_[0] +
                    (i >> blockShift_);
                const int* base = candidates_.data();
                return {cells_[cell] * quantum_, base + blockBegin_[block], base + blockBegin_[block + 1]};
            }
            if ((p.array() >= workspaceLower_.array()).all() && (p.array() <= workspaceUpper_.array()).all())
                return {band_, nullptr, nullptr};  // in the workspace, away from every obstacle
            return {0.0, everyObstacle_.data(), everyObstacle_.data() + everyObstacle_.size()};
        }

        /// Asks the memory system for p's cell ahead of a lookup (a hint; nothing else happens).
        void prefetch(const Eigen::Vector3d& p) const
        {
            const Eigen::Vector3d g = (p - origin_) * inverseCell_;
            if (g.x() >= 0.0 && g.y() >= 0.0 && g.z() >= 0.0 && g.x() < size_[0] && g.y() < size_[1] &&
                g.z() < size_[2])
                __builtin_prefetch(
                    &cells_[(static_cast<std::size_t>(g.z()) * size_[1] + static_cast<std::size_t>(g.y())) *
                                size_[0] +
                            static_cast<std::size_t>(g.x())]);
        }

        std::size_t obstacleCount() const { return obstacles_.size(); }
        const ObstacleShape& obstacle(std::size_t i) const { return obstacles_[i]; }
        double band() const { return band_; }
        double cellSize() const { return cell_; }
        std::size_t cellCount() const { return cells_.size(); }

      private:
        std::vector<ObstacleShape> obstacles_;
        std::vector<int> everyObstacle_;
        Eigen::Vector3d workspaceLower_, workspaceUpper_;
        Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};  ///< corner of cell (0, 0, 0)
        double cell_{0.0}, inverseCell_{0.0}, band_{0.0}, quantum_{0.0};
        int size_[3]{0, 0, 0};
        int blocks_[3]{0, 0, 0};
        int blockShift_{3};
        std::vector<std::uint8_t> cells_;  ///< lower bounds in units of quantum_ (band / 255)
        std::vector<std::uint32_t>
            blockBegin_;  ///< candidates of block b: [blockBegin_[b], blockBegin_[b + 1])
        std::vector<int> candidates_;
    };
}  // namespace ompl_mgs
