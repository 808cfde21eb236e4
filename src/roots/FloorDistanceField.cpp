#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/FloorDistanceField.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "RootSelectionSteps.h"

namespace ompl_mgs
{
    FloorDistanceField::FloorDistanceField(std::vector<WorkspaceObstacle> obstacles,
                                           FloorFieldSettings settings)
        : obstacles_(std::move(obstacles)), settings_(std::move(settings))
    {
        if (!(settings_.cellSize > 0.0))
            throw InputError("FloorDistanceField: cell size", "must be positive");
        if (!(settings_.zMax > settings_.zMin))
            throw InputError("FloorDistanceField: height band", "zMax must exceed zMin");
        if (settings_.bounds.isEmpty())
            throw InputError("FloorDistanceField: bounds", "empty");
        if (!(settings_.inflation >= 0.0))
            throw InputError("FloorDistanceField: inflation", "must be >= 0");
        if (!(settings_.clearance >= 0.0) || !std::isfinite(settings_.clearance))
            throw InputError("FloorDistanceField: clearance", "must be >= 0 and finite");
        if (!(settings_.nearFactor >= 1.0) || !(settings_.nearFactor <= OCCUPIED_FACTOR))
            throw InputError("FloorDistanceField: near factor",
                             "must be in [1, " + std::to_string(OCCUPIED_FACTOR) + "]");
        requireObstacleGeometry(obstacles_, "FloorDistanceField");
    }

    const OccupancyGrid2D& FloorDistanceField::grid()
    {
        if (!grid_)
        {
            grid_ = std::make_unique<OccupancyGrid2D>(settings_.bounds.min(), settings_.bounds.max(),
                                                      settings_.cellSize);
            voxelizeObstacles(obstacles_, settings_.inflation, settings_.zMin, settings_.zMax, *grid_);
            if (settings_.clearance > settings_.inflation && settings_.nearFactor > 1.0)
            {
                near_ = std::make_unique<OccupancyGrid2D>(settings_.bounds.min(), settings_.bounds.max(),
                                                          settings_.cellSize);
                voxelizeObstacles(obstacles_, settings_.clearance, settings_.zMin, settings_.zMax, *near_);
            }
        }
        return *grid_;
    }

    void FloorDistanceField::prepare(double goalX, double goalY)
    {
        const OccupancyGrid2D& cells = grid();
        const Eigen::Vector2i size = cells.size();
        distance_.assign(cells.cellCount(), std::numeric_limits<double>::infinity());
        const std::size_t goal = cells.index(cells.clampedCellOf(Eigen::Vector2d(goalX, goalY)));
        // Dijkstra; ties by cell index, so the field never depends on anything but the grid and the goal.
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        distance_[goal] = 0.0;
        open.push({0.0, goal});
        const double step = settings_.cellSize;
        const double diagonal = step * std::sqrt(2.0);
        while (!open.empty())
        {
            const auto [d, i] = open.top();
            open.pop();
            if (d > distance_[i])
                continue;
            const Eigen::Vector2i c = cells.cell(i);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (dx == 0 && dy == 0)
                        continue;
                    const Eigen::Vector2i n(c.x() + dx, c.y() + dy);
                    if (n.x() < 0 || n.y() < 0 || n.x() >= size.x() || n.y() >= size.y())
                        continue;
                    const std::size_t j = cells.index(n);
                    const double factor = cells.occupied(j)             ? OCCUPIED_FACTOR
                                          : near_ && near_->occupied(j) ? settings_.nearFactor
                                                                        : 1.0;
                    const double cost = (dx != 0 && dy != 0 ? diagonal : step) * factor;
                    if (d + cost < distance_[j])
                    {
                        distance_[j] = d + cost;
                        open.push({distance_[j], j});
                    }
                }
        }
    }

    double FloorDistanceField::distance(double x, double y) const
    {
        if (distance_.empty())
            return 0.0;
        const OccupancyGrid2D& cells = *grid_;
        const Eigen::Vector2d p(x, y);
        const Eigen::Vector2i c = cells.clampedCellOf(p);
        // Outside the grid: the straight way to its edge first.
        const Eigen::Vector2d lower = cells.lower(), upper = cells.upper();
        const Eigen::Vector2d clamped = p.cwiseMax(lower).cwiseMin(upper);
        return distance_[cells.index(c)] + (p - clamped).norm();
    }
}  // namespace ompl_mgs
