#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
    void checkInputs(const std::vector<ompl_mgs::WorkspaceObstacle>& obstacles, double inflation)
    {
        if (!(inflation >= 0.0) || !std::isfinite(inflation))
            throw ompl_mgs::InputError("voxelizeObstacles: inflation",
                                       "must be finite and >= 0, got " + std::to_string(inflation));
        for (std::size_t i = 0; i < obstacles.size(); ++i)
            if (!obstacles[i].geometry)
                throw ompl_mgs::InputError("voxelizeObstacles: obstacle " + std::to_string(i),
                                           "geometry is null");
    }

    /// A probe shape moved over the cells and collided with one obstacle; built once per obstacle.
    class Probe
    {
      public:
        explicit Probe(std::shared_ptr<fcl::CollisionGeometryd> shape) : object_(std::move(shape)) {}
        bool hits(const Eigen::Vector3d& centre, const fcl::CollisionObjectd& obstacle)
        {
            object_.setTranslation(centre);
            object_.computeAABB();
            result_.clear();
            return fcl::collide(&object_, &obstacle, request_, result_) > 0;
        }

      private:
        fcl::CollisionObjectd object_;
        fcl::CollisionRequestd request_;  // one contact is enough
        fcl::CollisionResultd result_;
    };

    /// Inclusive index range of the cells whose centres lie in [lo, hi] along one axis.
    void cellRange(double lo, double hi, double gridLower, double resolution, int cells, int& first,
                   int& last)
    {
        first = std::max(0, static_cast<int>(std::ceil((lo - gridLower) / resolution - 0.5)));
        last = std::min(cells - 1, static_cast<int>(std::floor((hi - gridLower) / resolution - 0.5)));
    }
}  // namespace

Eigen::AlignedBox3d ompl_mgs::worldAabb(const WorkspaceObstacle& obstacle)
{
    obstacle.geometry->computeLocalAABB();
    const fcl::AABBd& local = obstacle.geometry->aabb_local;
    Eigen::AlignedBox3d box;
    for (int corner = 0; corner < 8; ++corner)
    {
        const Eigen::Vector3d p((corner & 1) ? local.max_.x() : local.min_.x(),
                                (corner & 2) ? local.max_.y() : local.min_.y(),
                                (corner & 4) ? local.max_.z() : local.min_.z());
        box.extend(obstacle.pose * p);
    }
    return box;
}

void ompl_mgs::voxelizeObstacles(const std::vector<WorkspaceObstacle>& obstacles, double inflation,
                                 OccupancyGrid3D& grid)
{
    checkInputs(obstacles, inflation);
    const double res = grid.resolution();
    const double halfDiagonal = 0.5 * std::sqrt(3.0) * res;
    // The sphere test covers every cell a box test would when the inflation reaches the cell's corners.
    const bool needBoxTest = inflation < halfDiagonal;
    for (const WorkspaceObstacle& obstacle : obstacles)
    {
        const fcl::CollisionObjectd object(obstacle.geometry, obstacle.pose);
        std::unique_ptr<Probe> sphere;
        if (inflation > 0.0)
            sphere = std::make_unique<Probe>(std::make_shared<fcl::Sphered>(inflation));
        std::unique_ptr<Probe> box;
        if (needBoxTest)
            box = std::make_unique<Probe>(std::make_shared<fcl::Boxd>(res, res, res));
        const Eigen::AlignedBox3d aabb = worldAabb(obstacle);
        // A cell centre farther than this from the AABB can pass neither test.
        const double pad = std::max(inflation, needBoxTest ? halfDiagonal : 0.0);
        int first[3], last[3];
        for (int d = 0; d < 3; ++d)
            cellRange(aabb.min()[d] - pad, aabb.max()[d] + pad, grid.lower()[d], res, grid.size()[d],
                      first[d], last[d]);
        for (int z = first[2]; z <= last[2]; ++z)
            for (int y = first[1]; y <= last[1]; ++y)
                for (int x = first[0]; x <= last[0]; ++x)
                {
                    const Eigen::Vector3i c(x, y, z);
                    const std::size_t i = grid.index(c);
                    if (grid.occupied(i))
                        continue;
                    const Eigen::Vector3d centre = grid.centre(c);
                    if ((sphere && sphere->hits(centre, object)) || (box && box->hits(centre, object)))
                        grid.setOccupied(i, true);
                }
    }
}

void ompl_mgs::voxelizeObstacles(const std::vector<WorkspaceObstacle>& obstacles, double inflation,
                                 double zMin, double zMax, OccupancyGrid2D& grid)
{
    checkInputs(obstacles, inflation);
    if (!(zMax > zMin) || !std::isfinite(zMin) || !std::isfinite(zMax))
        throw InputError("voxelizeObstacles: height band", "zMax must exceed zMin");
    const double res = grid.resolution();
    const double halfDiagonal = 0.5 * std::sqrt(2.0) * res;
    const bool needBoxTest = inflation < halfDiagonal;
    const double height = zMax - zMin;
    const double zMid = 0.5 * (zMin + zMax);
    for (const WorkspaceObstacle& obstacle : obstacles)
    {
        const fcl::CollisionObjectd object(obstacle.geometry, obstacle.pose);
        const Eigen::AlignedBox3d aabb = worldAabb(obstacle);
        if (aabb.max().z() < zMin || aabb.min().z() > zMax)
            continue;  // entirely above or below the band
        // FCL cylinders lie along z, centred: the disc of radius `inflation` swept through the band, which is
        // what a base of that inscribed radius and height occupies (a capsule's round ends would also take
        // in obstacles up to `inflation` above the band, such as a beam over a tunnel the robot fits under).
        std::unique_ptr<Probe> disc;
        if (inflation > 0.0)
            disc = std::make_unique<Probe>(std::make_shared<fcl::Cylinderd>(inflation, height));
        std::unique_ptr<Probe> column;
        if (needBoxTest)
            column = std::make_unique<Probe>(std::make_shared<fcl::Boxd>(res, res, height));
        const double pad = std::max(inflation, needBoxTest ? halfDiagonal : 0.0);
        int first[2], last[2];
        for (int d = 0; d < 2; ++d)
            cellRange(aabb.min()[d] - pad, aabb.max()[d] + pad, grid.lower()[d], res, grid.size()[d],
                      first[d], last[d]);
        for (int y = first[1]; y <= last[1]; ++y)
            for (int x = first[0]; x <= last[0]; ++x)
            {
                const Eigen::Vector2i c(x, y);
                const std::size_t i = grid.index(c);
                if (grid.occupied(i))
                    continue;
                const Eigen::Vector2d xy = grid.centre(c);
                const Eigen::Vector3d centre(xy.x(), xy.y(), zMid);
                if ((disc && disc->hits(centre, object)) || (column && column->hits(centre, object)))
                    grid.setOccupied(i, true);
            }
    }
}
