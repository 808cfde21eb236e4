#pragma once
// The end effector's workspace for one scene and its goal, shared by the workspace heuristic and workspace
// root selection, so that a query runs Algorithm 2's backward BFS once:
//  - an occupancy grid (voxelSize cells over the given bounds, or the reach sphere of the tip link around the
//    planning frame's origin; obstacles inflated by `inflation` so that the hand, not a point, fits), built
//    once, on first use (scene preprocessing: its time is reported apart, gridSeconds());
//  - per query, the backward BFS from the goal's cell (WorkspaceAttractors: depths, and attractors when root
//    selection asks for them) and the distance field made from its depths (WorkspaceDistanceField: defined
//    everywhere, also in cells the BFS cannot reach, so heuristics built on it keep searches complete). A
//    goal inside an inflated obstacle starts the BFS from the nearest free cell.
// As a WorkspaceDistance it is what the lattice planners' "bfs" heuristics read.

#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/OccupancyGrid3D.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>
#include <ompl_mgs/roots/WorkspaceDistanceField.h>
#include <ompl_mgs/search/WorkspaceDistance.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

namespace ompl_mgs
{
    struct WorkspaceGridSettings
    {
        double voxelSize{ARM_VOXEL_SIZE};
        double inflation{DEFAULT_INFLATION};
        /// Workspace bounds of the grid; empty = +- reachRadius around the origin, cells outside the reach
        /// sphere closed.
        std::optional<Eigen::AlignedBox3d> bounds;
        double reachRadius{0.0};
    };

    class WorkspaceGoalField : public WorkspaceDistance
    {
      public:
        /// Throws InputError for a non-positive voxel size, a negative inflation, an obstacle without
        /// geometry, or neither bounds nor a reach radius.
        WorkspaceGoalField(std::vector<WorkspaceObstacle> obstacles, WorkspaceGridSettings settings);

        /// The occupancy grid (built on first use).
        const OccupancyGrid3D& grid();
        /// Seconds spent building the grid (once).
        double gridSeconds() const { return gridSeconds_; }

        /// The BFS from the first goal's cell, always run anew (the planners call it once per query).
        void prepare(const std::vector<std::array<double, 3>>& goals) override;
        /// The same, giving up (false, nothing prepared) once stop() says so; the grid, once built, stays.
        bool prepareUntil(const std::vector<std::array<double, 3>>& goals,
                          const std::function<bool()>& stop) override;
        /// The BFS from goal's cell unless the last one started there (root selection after the heuristic),
        /// with its attractors (prepare computes the depths alone); false when stop() ended it first.
        bool prepareFor(const Eigen::Vector3d& goal, const std::function<bool()>& stop = {});
        bool prepared() const { return static_cast<bool>(field_); }
        /// Seconds the last BFS and distance field took.
        double bfsSeconds() const { return bfsSeconds_; }

        double distance(const double xyz[3]) const override;
        double cellSize() const override { return settings_.voxelSize; }

        /// The BFS of the last prepare (null before).
        const WorkspaceAttractors* attractors() const { return bfs_.get(); }
        std::shared_ptr<const WorkspaceDistanceField> distanceField() const { return field_; }
        const Eigen::Vector3d& goalPosition() const { return goal_; }
        const WorkspaceGridSettings& settings() const { return settings_; }

      private:
        std::vector<WorkspaceObstacle> obstacles_;
        WorkspaceGridSettings settings_;
        std::unique_ptr<OccupancyGrid3D> grid_;
        double gridSeconds_{0.0};
        std::unique_ptr<WorkspaceAttractors> bfs_;
        std::shared_ptr<const WorkspaceDistanceField> field_;
        std::size_t goalCell_{0};
        Eigen::Vector3d goal_{Eigen::Vector3d::Zero()};
        double bfsSeconds_{0.0};
    };
}  // namespace ompl_mgs
