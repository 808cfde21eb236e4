#pragma once
// The floor a mobile base drives on, for one scene: a 2D grid of the obstacles in the base's height band,
// grown by the base's inscribed radius, and per query a Dijkstra from the goal base position (8-connected,
// cell and diagonal steps). Cells in obstacles are not walls but cost OCCUPIED_FACTOR times as much to
// cross, so the distance is finite everywhere (also from or to a position inside an obstacle) while free
// floor is always preferred; cells closer to an obstacle than the base's circumscribed radius cost a
// smaller factor. Implements the search core's PlanarBaseDistance.

#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/OccupancyGrid2D.h>
#include <ompl_mgs/search/PlanarBaseDistance.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    struct FloorFieldSettings
    {
        double cellSize{0.05};
        /// Obstacles grow by this (the base's inscribed radius: a lower bound on the room it needs).
        double inflation{0.0};
        /// Cells nearer an obstacle than this (the base's circumscribed radius: room for any heading), but
        /// not within `inflation`, cost nearFactor per step: the way keeps off corners a long base cannot
        /// turn round, yet still goes through a passage only a well-turned base fits. 0 (or <= inflation) =
        /// none.
        double clearance{0.0};
        double nearFactor{1.0};
        /// The height band of the base's own geometry: only obstacles reaching into it block the floor.
        double zMin{0.0};
        double zMax{0.3};
        Eigen::AlignedBox2d bounds;
    };

    class FloorDistanceField : public PlanarBaseDistance
    {
      public:
        static constexpr double OCCUPIED_FACTOR = 100.0;

        /// Throws InputError for a non-positive cell size, an empty band or bounds, an obstacle without
        /// geometry.
        FloorDistanceField(std::vector<WorkspaceObstacle> obstacles, FloorFieldSettings settings);

        void prepare(double goalX, double goalY) override;
        double distance(double x, double y) const override;

        /// The grid of obstacles grown by the inflation (built on first use, with the clearance grid).
        const OccupancyGrid2D& grid();
        const FloorFieldSettings& settings() const { return settings_; }

      private:
        std::vector<WorkspaceObstacle> obstacles_;
        FloorFieldSettings settings_;
        std::unique_ptr<OccupancyGrid2D> grid_;
        std::unique_ptr<OccupancyGrid2D> near_;  ///< obstacles grown by the clearance; null without one
        std::vector<double> distance_;
    };
}  // namespace ompl_mgs
