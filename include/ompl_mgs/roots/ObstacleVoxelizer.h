#pragma once
// Occupancy from FCL obstacles (paper appendix "Root Selection": voxels marked occupied near obstacle
// geometry, obstacles inflated by the gripper's size). Only the cells inside each obstacle's inflated world
// AABB are tested.

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/roots/OccupancyGrid2D.h>
#include <ompl_mgs/roots/OccupancyGrid3D.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    /// One obstacle: its geometry placed in the world.
    struct WorkspaceObstacle
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
    };

    /// Appendix defaults: 2 cm voxels for arms, 5 cm for mobile manipulators, 5 cm inflation.
    constexpr double ARM_VOXEL_SIZE = 0.02;
    constexpr double MOBILE_VOXEL_SIZE = 0.05;
    constexpr double DEFAULT_INFLATION = 0.05;

    /// Marks occupied every cell whose centre lies within `inflation` of an obstacle or whose box intersects
    /// one (the second test only matters when inflation is below half the cell diagonal). Cells are only ever
    /// set, never cleared, so several calls accumulate. Throws InputError for a null geometry or a negative
    /// inflation.
    void voxelizeObstacles(const std::vector<WorkspaceObstacle>& obstacles, double inflation,
                           OccupancyGrid3D& grid);

    /// 2D: a cell is occupied when an obstacle meets the vertical cylinder of radius `inflation` over the
    /// band [zMin, zMax] around its centre, or the cell's column of that height (obstacles projected onto
    /// x-y within the height band; nothing above or below the band counts). Throws InputError for
    /// zMax <= zMin.
    void voxelizeObstacles(const std::vector<WorkspaceObstacle>& obstacles, double inflation, double zMin,
                           double zMax, OccupancyGrid2D& grid);

    /// The world-frame AABB of an obstacle (from its local AABB's eight corners).
    Eigen::AlignedBox3d worldAabb(const WorkspaceObstacle& obstacle);
}  // namespace ompl_mgs
