// The closed-form distances of spheres and capsules that certified motions use near contact (AxisDistance.h):
// never above the true distance, and within micrometres of it.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <memory>
#include <random>

#include "../../src/scene/AxisDistance.h"

using namespace ompl_mgs;

namespace
{
    Eigen::Vector3d randomPoint(std::mt19937& engine, double half)
    {
        std::uniform_real_distribution<double> u(-half, half);
        return {u(engine), u(engine), u(engine)};
    }

    /// The smallest distance over n + 1 evenly spaced points of the segment: at least the true minimum, and
    /// above it by at most half a spacing.
    double sampledDistance(const ObstacleShape& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           double r, int n)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= n; ++i)
            best = std::min(best, o.distance(a + (b - a) * (static_cast<double>(i) / n)) - r);
        return best;
    }
}  // namespace

TEST_CASE("capsules against a box and a cylinder: a lower bound within micrometres")
{
    std::mt19937 engine(7);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0.1, -0.05, 0.02);
    const auto placed = [&](std::shared_ptr<fcl::CollisionGeometryd> g)
    {
        auto object = std::make_unique<fcl::CollisionObjectd>(g, pose);
        object->computeAABB();
        return ObstacleShape(*object);
    };
    for (const ObstacleShape& o : {placed(std::make_shared<fcl::Boxd>(0.4, 0.2, 0.02)),
                                   placed(std::make_shared<fcl::Cylinderd>(0.1, 0.3))})
    {
        REQUIRE(axisDistanceApplies(o, false));
        for (int k = 0; k < 300; ++k)
        {
            const Eigen::Vector3d a = randomPoint(engine, 0.4), b = a + randomPoint(engine, 0.15);
            const double r = 0.02;
            const double exact = segmentObstacleDistance(o, a, b, r);
            const double sampled = sampledDistance(o, a, b, r, 20000);
            CHECK(exact <= sampled + 1e-12);
            CHECK(exact >= sampled - (b - a).norm() / 20000 - 1e-8);
            // Asked only whether it reaches `below`: a lower bound still, and either at least `below` or
            // (when the distance is below it) as exact as before.
            for (const double below : {exact - 0.05, exact - 1e-4, exact + 1e-4})
            {
                const double bounded = segmentObstacleDistance(o, a, b, r, below);
                CHECK(bounded <= exact + 1e-12);
                CHECK((bounded >= below || bounded >= exact - 1e-12));
                if (below > exact)
                    CHECK(bounded == exact);
            }
        }
    }
    // A capsule parallel to a board's face: the distance is the same all along it.
    const ObstacleShape board = placed(std::make_shared<fcl::Boxd>(0.4, 0.2, 0.02));
    const Eigen::Vector3d normal = pose.linear().col(2), along = pose.linear().col(0);
    const Eigen::Vector3d a = pose.translation() + normal * 0.035 - along * 0.1;
    CHECK(segmentObstacleDistance(board, a, a + 0.2 * along, 0.02) == Approx(0.005).margin(1e-8));
    CHECK(segmentObstacleDistance(board, a, a + 0.2 * along, 0.02) <= 0.005 + 1e-12);
    // Penetration: negative.
    CHECK(segmentObstacleDistance(board, pose.translation() - along * 0.3, pose.translation() + along * 0.3,
                                  0.02) < -0.02);
}

TEST_CASE("segment distances: FCL's capsule distance, crossing, parallel and degenerate segments")
{
    std::mt19937 engine(11);
    for (int k = 0; k < 2000; ++k)
    {
        const Eigen::Vector3d a0 = randomPoint(engine, 0.3), a1 = a0 + randomPoint(engine, 0.2);
        const Eigen::Vector3d b0 = randomPoint(engine, 0.3), b1 = b0 + randomPoint(engine, 0.2);
        const double d = segmentSegmentDistance(a0, a1, b0, b1);
        // Against sampling: at least the true distance's lower side.
        double sampled = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= 200; ++i)
        {
            const Eigen::Vector3d p = a0 + (a1 - a0) * (i / 200.0);
            const Eigen::Vector3d q = b1 - b0;
            const double t = std::clamp((p - b0).dot(q) / q.squaredNorm(), 0.0, 1.0);
            sampled = std::min(sampled, (b0 + t * q - p).norm());
        }
        CHECK(d <= sampled + 1e-12);
        CHECK(d >= sampled - (a1 - a0).norm() / 400 - 1e-12);
    }
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                          z = Eigen::Vector3d::UnitZ();
    CHECK(segmentSegmentDistance(-x, x, -y + 0.3 * z, y + 0.3 * z) == Approx(0.3).margin(1e-12));  // crossing
    CHECK(segmentSegmentDistance(-x, x, -x + 0.2 * y, x + 0.2 * y) == Approx(0.2).margin(1e-12));  // parallel
    CHECK(segmentSegmentDistance(-x, x, 2 * x + 0.1 * y, 3 * x + 0.1 * y) ==
          Approx(std::sqrt(1.01)).margin(1e-12));                              // in line, apart
    CHECK(segmentSegmentDistance(z, z, -x, x) == Approx(1.0).margin(1e-12));   // a point
    CHECK(segmentSegmentDistance(-x, x, -x, x) == Approx(0.0).margin(1e-12));  // the same
}

TEST_CASE("sphere and capsule shapes of FCL geometry")
{
    const AxisShape capsule = axisShapeOf(fcl::Capsuled(0.05, 0.2), Eigen::Isometry3d::Identity());
    CHECK(capsule.valid);
    CHECK(capsule.radius == 0.05);
    CHECK(capsule.halfLength == 0.1);
    Eigen::Vector3d a, b;
    capsule.ends(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)), a, b);
    CHECK((a - Eigen::Vector3d(1, 0, -0.1)).norm() < 1e-15);
    CHECK((b - Eigen::Vector3d(1, 0, 0.1)).norm() < 1e-15);
    CHECK_FALSE(axisShapeOf(fcl::Boxd(1, 1, 1), Eigen::Isometry3d::Identity()).valid);
}

TEST_CASE("a cylinder's enclosing capsule holds every point of it and touches its rims")
{
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.linear() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 0, 1).normalized()).toRotationMatrix();
    offset.translation() = Eigen::Vector3d(0.1, 0.2, -0.3);
    const double radius = 0.095, length = 0.1;
    const AxisShape hull = enclosingCapsuleOf(fcl::Cylinderd(radius, length), offset);
    REQUIRE(hull.valid);
    CHECK_FALSE(enclosingCapsuleOf(fcl::Capsuled(0.1, 0.2), offset).valid);
    const Eigen::Isometry3d link(Eigen::Translation3d(1.0, -0.5, 0.2));
    Eigen::Vector3d a, b;
    hull.ends(link, a, b);
    std::mt19937 engine(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double farthest = 0.0;
    for (int k = 0; k < 5000; ++k)
    {
        // A point of the cylinder's surface or inside (its own frame, z along the axis), placed.
        const double angle = M_PI * u(engine), rho = k % 2 ? radius : radius * std::abs(u(engine));
        const Eigen::Vector3d local(rho * std::cos(angle), rho * std::sin(angle), 0.5 * length * u(engine));
        const Eigen::Vector3d p = link * offset * local;
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        const double d = (a + t * (b - a) - p).norm();
        CHECK(d <= hull.radius + 1e-12);
        farthest = std::max(farthest, d);
    }
    CHECK(farthest > hull.radius - 1e-9);  // the rim is on the capsule's surface: not a larger capsule
}
