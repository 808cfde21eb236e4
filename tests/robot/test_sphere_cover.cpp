// Sphere covers and the triangle tree under them: covers hold every point of the body (as FCL sees it),
// inner balls lie inside it, no cover point is farther from the body than the reported overshoot.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/robot/SphereCover.h>
#include <ompl_mgs/robot/TriangleBvh.h>

#include <catch2/catch.hpp>
#include <functional>
#include <memory>
#include <thread>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;

namespace
{
    struct Sampler
    {
        std::mt19937 engine{20261214u};
        double uniform(double lo, double hi) { return lo + (hi - lo) * uniformUnit(engine); }
        Eigen::Vector3d inBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
        {
            return Eigen::Vector3d(uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z()));
        }
        Eigen::Vector3d inBall(const Eigen::Vector3d& c, double r)
        {
            while (true)
            {
                const Eigen::Vector3d p(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
                if (p.squaredNorm() <= 1.0)
                    return c + r * p;
            }
        }
    };

    bool inUnion(const std::vector<CoverSphere>& spheres, const Eigen::Vector3d& p)
    {
        for (const CoverSphere& s : spheres)
            if ((p - s.center).norm() <= s.radius)
                return true;
        return false;
    }

    /// A body: its FCL geometry, signed distance (negative inside) and points that FCL tests.
    struct Body
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        std::function<double(const Eigen::Vector3d&)> signedDistance;
        std::function<Eigen::Vector3d(Sampler&)> samplePoint;  ///< of the solid, or of a mesh's triangles
    };

    Body boxBody(const Eigen::Vector3d& side)
    {
        const Eigen::Vector3d half = 0.5 * side;
        return {std::make_shared<fcl::Boxd>(side),
                [half](const Eigen::Vector3d& p)
                {
                    const Eigen::Vector3d q = p.cwiseAbs() - half;
                    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
                },
                [half](Sampler& s)
                {
                    return s.inBox(-half, half);
                }};
    }

    Body capsuleBody(double r, double length)
    {
        return {
            std::make_shared<fcl::Capsuled>(r, length),
            [r, length](const Eigen::Vector3d& p) {
                return (p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -0.5 * length, 0.5 * length))).norm() - r;
            },
            [r, length](Sampler& s)
            {
                while (true)
                {
                    const Eigen::Vector3d p = s.inBox(Eigen::Vector3d(-r, -r, -0.5 * length - r),
                                                      Eigen::Vector3d(r, r, 0.5 * length + r));
                    if ((p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -0.5 * length, 0.5 * length))).norm() <=
                        r)
                        return p;
                }
            }};
    }

    Body cylinderBody(double r, double length)
    {
        return {std::make_shared<fcl::Cylinderd>(r, length),
                [r, length](const Eigen::Vector3d& p)
                {
                    const Eigen::Vector2d q(p.head<2>().norm() - r, std::abs(p.z()) - 0.5 * length);
                    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
                },
                [r, length](Sampler& s)
                {
                    while (true)
                    {
                        const Eigen::Vector3d p = s.inBox(Eigen::Vector3d(-r, -r, -0.5 * length),
                                                          Eigen::Vector3d(r, r, 0.5 * length));
                        if (p.head<2>().norm() <= r)
                            return p;
                    }
                }};
    }

    Body meshBody(const std::shared_ptr<fcl::CollisionGeometryd>& geometry)
    {
        const auto& model = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*geometry);
        std::vector<Eigen::Vector3d> vertices(model.vertices, model.vertices + model.num_vertices);
        std::vector<TriangleBvh::Triangle> triangles;
        for (int t = 0; t < model.num_tris; ++t)
            triangles.push_back({static_cast<int>(model.tri_indices[t][0]),
                                 static_cast<int>(model.tri_indices[t][1]),
                                 static_cast<int>(model.tri_indices[t][2])});
        const auto bvh = std::make_shared<TriangleBvh>(vertices, triangles);
        return {geometry,
                [bvh](const Eigen::Vector3d& p)
                { return bvh->inside(p) ? -bvh->distance(p) : bvh->distance(p); },
                [bvh](Sampler& s)
                {
                    const auto& t = bvh->triangles()[static_cast<std::size_t>(std::min<double>(
                        bvh->triangles().size() - 1, s.uniform(0, bvh->triangles().size())))];
                    double u = s.uniform(0, 1), v = s.uniform(0, 1);
                    if (u + v > 1)
                    {
                        u = 1 - u;
                        v = 1 - v;
                    }
                    const auto& V = bvh->vertices();
                    return Eigen::Vector3d(V[t[0]] + u * (V[t[1]] - V[t[0]]) + v * (V[t[2]] - V[t[0]]));
                }};
    }

    void checkCover(const Body& body, const BodyCover& cover)
    {
        Sampler sampler;
        REQUIRE(cover.fineBegin.size() == cover.coarse.size() + 1);
        REQUIRE(cover.fineBegin.back() == static_cast<int>(cover.fine.size()));
        for (int i = 0; i < 3000; ++i)
        {
            const Eigen::Vector3d p = body.samplePoint(sampler);
            REQUIRE((p - cover.bound.center).norm() <= cover.bound.radius);
            REQUIRE(inUnion(cover.coarse, p));
            REQUIRE(inUnion(cover.fine, p));
        }
        for (const auto* level : {&cover.coarse, &cover.fine})
        {
            const double overshoot = level == &cover.coarse ? cover.coarseOvershoot : cover.fineOvershoot;
            for (const CoverSphere& s : *level)
                for (int i = 0; i < 60; ++i)
                {
                    REQUIRE(body.signedDistance(sampler.inBall(s.center, s.radius)) <= overshoot + 1e-9);
                    if (s.innerRadius > 0.0)
                        REQUIRE(body.signedDistance(sampler.inBall(s.center, 0.999 * s.innerRadius)) < 0.0);
                }
        }
        CHECK(cover.fineOvershoot <= cover.coarseOvershoot + 1e-12);
    }
}  // namespace

TEST_CASE("TriangleBvh: distances match brute force, a cube is closed and knows its inside", "[robot][cover]")
{
    std::vector<Eigen::Vector3d> vertices;
    for (int i = 0; i < 8; ++i)
        vertices.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.2 : -0.2, i & 4 ? 0.05 : -0.05);
    // Outward-facing triangles of the box.
    std::vector<TriangleBvh::Triangle> triangles{{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                                 {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                                 {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    const TriangleBvh cube(vertices, triangles);
    CHECK(cube.closed());
    CHECK(cube.volume() == Approx(0.2 * 0.4 * 0.1));
    Sampler sampler;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d p =
            sampler.inBox(Eigen::Vector3d::Constant(-0.3), Eigen::Vector3d::Constant(0.3));
        const Eigen::Vector3d q = p.cwiseAbs() - Eigen::Vector3d(0.1, 0.2, 0.05);
        const double exact = q.maxCoeff() > 0 ? q.cwiseMax(0.0).norm() : -q.maxCoeff();
        double brute = std::numeric_limits<double>::infinity();
        for (const auto& t : triangles)
            brute = std::min(
                brute,
                (closestPointOnTriangle(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]) - p).norm());
        REQUIRE(cube.distance(p) == Approx(brute).margin(1e-12));
        REQUIRE(cube.distance(p) == Approx(exact).margin(1e-12));
        if (std::abs(q.maxCoeff()) > 1e-6)
            REQUIRE(cube.inside(p) == (q.maxCoeff() < 0));
    }
    // One triangle missing, or one turned over: not closed, and never "inside".
    auto open = triangles;
    open.pop_back();
    CHECK_FALSE(TriangleBvh(vertices, open).closed());
    CHECK_FALSE(TriangleBvh(vertices, open).inside(Eigen::Vector3d::Zero()));
    auto flipped = triangles;
    std::swap(flipped[3][1], flipped[3][2]);
    CHECK_FALSE(TriangleBvh(vertices, flipped).closed());
}

TEST_CASE("Covers of primitives hold the solid; inner balls lie inside; overshoot bounds hold",
          "[robot][cover]")
{
    for (const Body& body :
         {boxBody({0.04, 0.2, 0.064}), boxBody({0.3, 0.3, 0.3}), boxBody({1.0, 0.02, 0.4}),
          capsuleBody(0.06, 0.2), capsuleBody(0.035, 0.0), cylinderBody(0.09, 0.14), cylinderBody(0.02, 0.5)})
    {
        const BodyCover cover = computeBodyCover(*body.geometry);
        INFO(cover.method);
        CHECK(cover.interior == BodyCover::Interior::Solid);
        CHECK(cover.coarse.size() <= 8);
        CHECK(cover.fine.size() <= 64);
        checkCover(body, cover);
    }
    const BodyCover ball = computeBodyCover(fcl::Sphered(0.1));
    CHECK(ball.coarse.size() == 1);
    CHECK(ball.coarse[0].radius == Approx(0.1));
    CHECK(ball.coarseOvershoot == Approx(0.0).margin(1e-9));
}

TEST_CASE("Covers of the meshed Panda's links hold their triangles", "[robot][cover]")
{
    PackageResolver packages;
    packages.addPackage("panda", ompl_mgs_test::robotsDir() + "/panda");
    const auto robot = RobotModel::load(ompl_mgs_test::robotsDir() + "/panda/panda_mesh.urdf",
                                        ompl_mgs_test::robotsDir() + "/panda/panda.srdf", packages);
    int meshes = 0;
    for (std::size_t link = 0; link < robot->linkCount(); ++link)
        for (std::size_t index = 0; index < robot->collisionGeometry(link).size(); ++index)
        {
            const LinkGeometry& shape = robot->collisionGeometry(link)[index];
            const BodyCover& cover = robot->cover(link, index);
            INFO(robot->linkName(link) << " " << shape.description);
            CHECK(cover.interior == BodyCover::Interior::ClosedSurface);
            checkCover(meshBody(shape.geometry), cover);
            // The arm links are tessellated capsules: their fine spheres reach at most a few mm past them
            // (boxes, as the hand, base and fingers, need more spheres for the same).
            if (shape.description.find("link0") == std::string::npos &&
                robot->linkName(link).find("link") != std::string::npos)
                CHECK(cover.fineOvershoot < 0.005);
            CHECK(cover.fineOvershoot < 0.025);
            ++meshes;
        }
    CHECK(meshes == 18);
}

TEST_CASE("A robot's covers are built once, on first use, and shared by every thread")
{
    PackageResolver packages;
    packages.addPackage("panda", ompl_mgs_test::robotsDir() + "/panda");
    const auto robot = RobotModel::load(ompl_mgs_test::robotsDir() + "/panda/panda.urdf",
                                        ompl_mgs_test::robotsDir() + "/panda/panda.srdf", packages);
    std::vector<std::pair<std::size_t, std::size_t>> shapes;
    for (std::size_t link = 0; link < robot->linkCount(); ++link)
        for (std::size_t index = 0; index < robot->collisionGeometry(link).size(); ++index)
            shapes.emplace_back(link, index);
    REQUIRE(shapes.size() > 5);
    // Two threads ask at once (as PRM's growing thread and a checker would); both get the same covers.
    std::vector<const BodyCover*> first(shapes.size()), second(shapes.size());
    std::thread other(
        [&]
        {
            for (std::size_t k = 0; k < shapes.size(); ++k)
                second[k] = &robot->cover(shapes[k].first, shapes[k].second);
        });
    for (std::size_t k = 0; k < shapes.size(); ++k)
        first[k] = &robot->cover(shapes[k].first, shapes[k].second);
    other.join();
    for (std::size_t k = 0; k < shapes.size(); ++k)
    {
        CHECK(first[k] == second[k]);
        CHECK(first[k] == &robot->cover(shapes[k].first, shapes[k].second));
        // The cached cover is the one computeBodyCover makes for that geometry.
        const LinkGeometry& shape = robot->collisionGeometry(shapes[k].first)[shapes[k].second];
        const BodyCover fresh = computeBodyCover(*shape.geometry);
        CHECK(fresh.coarse.size() == first[k]->coarse.size());
        CHECK(fresh.fine.size() == first[k]->fine.size());
        CHECK(fresh.coarseOvershoot == first[k]->coarseOvershoot);
    }
    CHECK_THROWS(robot->cover(robot->linkCount(), 0));
}
