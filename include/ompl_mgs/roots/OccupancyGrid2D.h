#pragma once
// A 2D grid over an axis-aligned rectangle of the x-y plane (for x-y-theta navigation): cells indexed x
// fastest. Cell (i, j) covers [lower + (i, j) * resolution, lower + (i + 1, j + 1) * resolution).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    class OccupancyGrid2D
    {
      public:
        /// Throws InputError for a non-positive resolution, an empty rectangle or more than 2^31 cells.
        OccupancyGrid2D(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double resolution);

        double resolution() const { return resolution_; }
        const Eigen::Vector2d& lower() const { return lower_; }
        Eigen::Vector2d upper() const { return lower_ + size_.cast<double>() * resolution_; }
        const Eigen::Vector2i& size() const { return size_; }
        std::size_t cellCount() const { return occupied_.size(); }

        bool contains(const Eigen::Vector2i& cell) const
        {
            return (cell.array() >= 0).all() && (cell.array() < size_.array()).all();
        }
        std::size_t index(const Eigen::Vector2i& cell) const
        {
            return static_cast<std::size_t>(cell.x()) +
                   static_cast<std::size_t>(size_.x()) * static_cast<std::size_t>(cell.y());
        }
        Eigen::Vector2i cell(std::size_t index) const;
        Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
        Eigen::Vector2i clampedCellOf(const Eigen::Vector2d& p) const;
        Eigen::Vector2d centre(const Eigen::Vector2i& cell) const
        {
            return lower_ + (cell.cast<double>().array() + 0.5).matrix() * resolution_;
        }
        Eigen::Vector2d centre(std::size_t index) const { return centre(cell(index)); }

        bool occupied(std::size_t index) const { return occupied_[index] != 0; }
        void setOccupied(std::size_t index, bool value) { occupied_[index] = value ? 1 : 0; }
        std::size_t occupiedCount() const;
        const std::vector<std::uint8_t>& occupancy() const { return occupied_; }

      private:
        Eigen::Vector2d lower_;
        double resolution_;
        Eigen::Vector2i size_;
        std::vector<std::uint8_t> occupied_;
    };
}  // namespace ompl_mgs
