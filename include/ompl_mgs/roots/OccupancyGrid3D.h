#pragma once
// A 3D voxel grid over an axis-aligned box of the workspace: cells indexed x fastest, then y, then z.
// Cell (i, j, k) covers [lower + (i, j, k) * resolution, lower + (i + 1, j + 1, k + 1) * resolution).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    class OccupancyGrid3D
    {
      public:
        /// Cells cover [lower, upper] (the upper side rounded up to whole cells). Throws InputError for a
        /// non-positive resolution, an empty box or more than 2^31 cells.
        OccupancyGrid3D(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double resolution);

        double resolution() const { return resolution_; }
        const Eigen::Vector3d& lower() const { return lower_; }
        Eigen::Vector3d upper() const { return lower_ + size_.cast<double>() * resolution_; }
        const Eigen::Vector3i& size() const { return size_; }
        std::size_t cellCount() const { return occupied_.size(); }

        bool contains(const Eigen::Vector3i& cell) const
        {
            return (cell.array() >= 0).all() && (cell.array() < size_.array()).all();
        }
        std::size_t index(const Eigen::Vector3i& cell) const
        {
            return static_cast<std::size_t>(cell.x()) +
                   static_cast<std::size_t>(size_.x()) *
                       (static_cast<std::size_t>(cell.y()) +
                        static_cast<std::size_t>(size_.y()) * static_cast<std::size_t>(cell.z()));
        }
        Eigen::Vector3i cell(std::size_t index) const;
        /// The cell holding point p (may be outside the grid: check contains()).
        Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
        /// The grid cell nearest to p: cellOf(p) clamped into the grid.
        Eigen::Vector3i clampedCellOf(const Eigen::Vector3d& p) const;
        Eigen::Vector3d centre(const Eigen::Vector3i& cell) const
        {
            return lower_ + (cell.cast<double>().array() + 0.5).matrix() * resolution_;
        }
        Eigen::Vector3d centre(std::size_t index) const { return centre(cell(index)); }

        bool occupied(std::size_t index) const { return occupied_[index] != 0; }
        void setOccupied(std::size_t index, bool value) { occupied_[index] = value ? 1 : 0; }
        std::size_t occupiedCount() const;
        const std::vector<std::uint8_t>& occupancy() const { return occupied_; }

      private:
        Eigen::Vector3d lower_;
        double resolution_;
        Eigen::Vector3i size_;
        std::vector<std::uint8_t> occupied_;
    };
}  // namespace ompl_mgs
