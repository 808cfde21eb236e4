// Occupancy grids, obstacle voxelisation and workspace k-means.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/WorkspaceKMeans.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

using namespace ompl_mgs;

TEST_CASE("OccupancyGrid3D index <-> cell <-> centre", "[roots][grid]")
{
    OccupancyGrid3D grid(Eigen::Vector3d(-1, 0, 0.5), Eigen::Vector3d(1, 0.5, 1.0), 0.1);
    CHECK(grid.size() == Eigen::Vector3i(20, 5, 5));
    CHECK(grid.cellCount() == 500);
    const Eigen::Vector3i c(3, 4, 2);
    CHECK(grid.cell(grid.index(c)) == c);
    CHECK(grid.index(c) == 3 + 20 * (4 + 5 * 2));
    CHECK(grid.centre(c).isApprox(Eigen::Vector3d(-0.65, 0.45, 0.75)));
    CHECK(grid.cellOf(Eigen::Vector3d(-0.65, 0.45, 0.75)) == c);
    CHECK(!grid.contains(grid.cellOf(Eigen::Vector3d(1.05, 0, 0.6))));
    CHECK(grid.clampedCellOf(Eigen::Vector3d(5, -5, 0.72)) == Eigen::Vector3i(19, 0, 2));
    CHECK_THROWS_AS(OccupancyGrid3D(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0), InputError);
    CHECK_THROWS_AS(OccupancyGrid3D(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 1), 0.1), InputError);
    OccupancyGrid2D flat(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0.3), 0.1);
    CHECK(flat.size() == Eigen::Vector2i(10, 3));
    CHECK(flat.cell(flat.index({7, 2})) == Eigen::Vector2i(7, 2));
    CHECK(flat.centre(Eigen::Vector2i(7, 2)).isApprox(Eigen::Vector2d(0.75, 0.25)));
}

TEST_CASE("Voxelising a box: exact cell counts with and without inflation", "[roots][grid]")
{
    // A 0.26 m cube centred at (0.55, 0.55, 0.55) covers [0.42, 0.68]: cell centres 0.45, 0.55, 0.65 inside.
    WorkspaceObstacle cube{std::make_shared<fcl::Boxd>(0.26, 0.26, 0.26), Eigen::Isometry3d::Identity()};
    cube.pose.translation() = Eigen::Vector3d(0.55, 0.55, 0.55);
    auto countFor = [&](double inflation)
    {
        OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.1);
        voxelizeObstacles({cube}, inflation, grid);
        return grid.occupiedCount();
    };
    // No inflation: cells whose box meets the cube: 4..6 per axis (cells 3 and 7 end 0.02 short of it).
    CHECK(countFor(0.0) == 27);
    // 0.05: no centre outside the cube comes within 0.07 - (cells 3, 7 centres are 0.07 away): still 27.
    CHECK(countFor(0.05) == 27);
    // 0.08: the six face layers (0.07 away) join; edges (0.099) and corners (0.121) stay free: 27 + 6 * 9.
    CHECK(countFor(0.08) == 81);
    // 0.11: the edges too (12 edges of 3 cells), corners (0.121) not: 81 + 36.
    CHECK(countFor(0.11) == 117);

    SECTION("a rotated box only touches cells near it")
    {
        WorkspaceObstacle slab{std::make_shared<fcl::Boxd>(0.6, 0.02, 0.02), Eigen::Isometry3d::Identity()};
        slab.pose.translate(Eigen::Vector3d(0.5, 0.5, 0.5))
            .rotate(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
        OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.05);
        voxelizeObstacles({slab}, 0.0, grid);
        CHECK(grid.occupiedCount() > 0);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (grid.occupied(i))
            {
                const Eigen::Vector3d p = grid.centre(i);
                CHECK(std::abs(p.x() - p.y()) < 0.1);
                CHECK(std::abs(p.z() - 0.5) < 0.05);
            }
    }
    SECTION("2D: projection within a height band")
    {
        auto count2d = [&](double zMin, double zMax, double inflation)
        {
            OccupancyGrid2D grid(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), 0.1);
            voxelizeObstacles({cube}, inflation, zMin, zMax, grid);
            return grid.occupiedCount();
        };
        CHECK(count2d(0.0, 0.3, 0.1) == 0);  // the cube starts 0.12 above the band
        CHECK(count2d(0.0, 0.4, 0.0) == 0);  // 0.02 above it, no inflation
        CHECK(count2d(0.0, 1.0, 0.0) == 9);  // the band crosses the cube: its 3 x 3 footprint
        // 0.02 above the band: a base of that height passes under it however wide it is (a capsule-shaped
        // probe, as before 2026-12-18, took 21 cells here).
        CHECK(count2d(0.0, 0.4, 0.1) == 0);
        // The band crosses the cube: its footprint grown by 0.1, the side rows (0.07 away) and the corners
        // (0.099) too: 5 x 5.
        CHECK(count2d(0.0, 0.5, 0.1) == 25);
        CHECK(count2d(0.6, 2.0, 0.1) == 25);  // the band starts inside the cube
    }
    CHECK_THROWS_AS(countFor(-0.1), InputError);
    OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.1);
    CHECK_THROWS_AS(voxelizeObstacles({WorkspaceObstacle{}}, 0.0, grid), InputError);
}

TEST_CASE("k-means: separated blobs give their centre points as representatives", "[roots][kmeans]")
{
    std::vector<Eigen::Vector3d> points;
    const std::vector<Eigen::Vector3d> centres{{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
    // Each blob: four points around its centre, then the centre (indices 4, 9, 14).
    for (const auto& c : centres)
    {
        for (const auto& d :
             std::vector<Eigen::Vector3d>{{0.02, 0, 0}, {-0.02, 0, 0}, {0, 0.02, 0}, {0, -0.02, 0}})
            points.push_back(c + d);
        points.push_back(c);
    }
    for (std::uint32_t seed : {1u, 2u, 7u, 12345u})
    {
        const KMeansResult r = workspaceKMeans(points, 3, seed);
        CHECK(r.representatives == std::vector<std::size_t>{4, 9, 14});
        for (std::size_t i = 0; i < points.size(); ++i)
            CHECK(r.assignment[i] == r.assignment[(i / 5) * 5]);
    }
}

TEST_CASE("k-means: deterministic, real representatives, k >= n returns all", "[roots][kmeans]")
{
    std::vector<Eigen::Vector3d> points;
    std::mt19937 rng(3);
    for (int i = 0; i < 200; ++i)
    {
        // One draw per statement: the order of evaluation of function arguments is unspecified.
        const double x = uniformUnit(rng);
        const double y = uniformUnit(rng);
        const double z = uniformUnit(rng);
        points.emplace_back(x, y, z);
    }
    const KMeansResult a = workspaceKMeans(points, 9, 42);
    const KMeansResult b = workspaceKMeans(points, 9, 42);
    CHECK(a.representatives == b.representatives);
    CHECK(a.assignment == b.assignment);
    REQUIRE(a.centroids.size() == b.centroids.size());
    for (std::size_t c = 0; c < a.centroids.size(); ++c)
        CHECK((a.centroids[c].array() == b.centroids[c].array()).all());  // bit for bit
    CHECK(a.representatives.size() == 9);
    CHECK(std::set<std::size_t>(a.representatives.begin(), a.representatives.end()).size() == 9);
    for (std::size_t rep : a.representatives)
    {
        REQUIRE(rep < points.size());
        // The representative is the member of its cluster nearest the centroid.
        const std::size_t c = a.assignment[rep];
        for (std::size_t i = 0; i < points.size(); ++i)
            if (a.assignment[i] == c)
                CHECK((points[rep] - a.centroids[c]).norm() <= (points[i] - a.centroids[c]).norm());
    }
    // Each point is assigned to its nearest centroid (Lloyd converged or reassigned at the end).
    for (std::size_t i = 0; i < points.size(); ++i)
        for (const auto& centroid : a.centroids)
            CHECK((points[i] - a.centroids[a.assignment[i]]).norm() <= (points[i] - centroid).norm());

    const KMeansResult all =
        workspaceKMeans(std::vector<Eigen::Vector3d>(points.begin(), points.begin() + 5), 5, 1);
    CHECK(all.representatives == std::vector<std::size_t>{0, 1, 2, 3, 4});
    CHECK(workspaceKMeans(points, 0, 1).representatives.empty());
    CHECK(workspaceKMeans({}, 3, 1).representatives.empty());
    for (int i = 0; i < 1000; ++i)
    {
        const double u = uniformUnit(rng);
        CHECK((u >= 0.0 && u < 1.0));
    }
    CHECK(unitFromBits(0xffffffffu, 0xffffffffu) < 1.0);
    CHECK(unitFromBits(0, 0) == 0.0);
}
