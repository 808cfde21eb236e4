// FloorDistanceField: the way around a wall on the floor, finite inside obstacles, heights outside the band
// ignored, steps near obstacles dearer.
#include <fcl/geometry/shape/box.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/FloorDistanceField.h>

#include <catch2/catch.hpp>
#include <cmath>

using namespace ompl_mgs;

namespace
{
    WorkspaceObstacle box(double sx, double sy, double sz, double x, double y, double z)
    {
        WorkspaceObstacle o;
        o.geometry = std::make_shared<fcl::Boxd>(sx, sy, sz);
        o.pose = Eigen::Isometry3d::Identity();
        o.pose.translation() = Eigen::Vector3d(x, y, z);
        return o;
    }

    FloorFieldSettings settings()
    {
        FloorFieldSettings s;
        s.cellSize = 0.05;
        s.inflation = 0.0;
        s.zMin = 0.0;
        s.zMax = 0.3;
        s.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(2.0, 2.0));
        return s;
    }
}  // namespace

TEST_CASE("FloorDistanceField goes around a wall and stays finite inside it", "[roots][floor]")
{
    // A wall along y at x = 0 from y = -1.5 to 1.5, low enough to block the base.
    FloorDistanceField field({box(0.1, 3.0, 0.5, 0.0, 0.0, 0.25)}, settings());
    field.prepare(1.0, 0.0);
    CHECK(field.distance(1.0, 0.0) == Approx(0.0).margin(1e-12));
    // Free straight line on the goal's side: within the 8-connected grid's stretch of Euclidean (<= 8.3%).
    const double direct = field.distance(1.0, 1.0);
    CHECK(direct >= 1.0 - 0.05);
    CHECK(direct <= 1.083 + 0.05);
    // Behind the wall: around its end (at y = 1.5), far longer than the 2 m straight line through it.
    const double around = field.distance(-1.0, 0.0);
    const double viaEnd = 2.0 * std::hypot(1.0, 1.55);
    CHECK(around >= viaEnd - 0.1);
    CHECK(around <= viaEnd * 1.083 + 0.1);
    // Inside the wall: finite (crossing costs OCCUPIED_FACTOR per metre), so searches stay complete.
    CHECK(std::isfinite(field.distance(0.0, 0.0)));
    // Outside the grid: the straight way to the edge is added.
    CHECK(field.distance(3.0, 0.0) == Approx(field.distance(2.0 - 0.025, 0.0) + 1.0).margin(0.06));
}

TEST_CASE("FloorDistanceField ignores what lies above the base's band, and inflation narrows gaps",
          "[roots][floor]")
{
    // A table top at 0.7 m: above the band, the base drives under it.
    FloorDistanceField under({box(1.0, 3.8, 0.05, 0.0, 0.0, 0.7)}, settings());
    under.prepare(1.0, 0.0);
    CHECK(under.distance(-1.0, 0.0) <= 2.0 * 1.01 + 0.05);

    // Two walls with a 0.3 m gap: free for a point, closed for a base of radius 0.2 (it detours or crosses).
    const std::vector<WorkspaceObstacle> walls{box(0.1, 1.85, 0.5, 0.0, 1.075, 0.25),
                                               box(0.1, 1.85, 0.5, 0.0, -1.075, 0.25)};
    FloorDistanceField point(walls, settings());
    point.prepare(1.0, 0.0);
    FloorFieldSettings wide = settings();
    wide.inflation = 0.2;
    FloorDistanceField robot(walls, wide);
    robot.prepare(1.0, 0.0);
    CHECK(point.distance(-1.0, 0.0) <= 2.1);
    CHECK(robot.distance(-1.0, 0.0) > point.distance(-1.0, 0.0) + 0.5);
}

TEST_CASE("FloorDistanceField: steps within the clearance cost more, a passage only they reach stays open",
          "[roots][floor]")
{
    FloorFieldSettings plain = settings();
    plain.inflation = 0.1;
    FloorFieldSettings careful = plain;
    careful.clearance = 0.5;
    careful.nearFactor = 3.0;

    // A post: from a point 0.25 m off it (outside the inflation, inside the clearance) the way out of the
    // clearance band costs three times as much; far from it nothing changes.
    const std::vector<WorkspaceObstacle> post{box(0.2, 0.2, 0.5, 0.0, 0.0, 0.25)};
    FloorDistanceField a(post, plain), b(post, careful);
    a.prepare(1.5, 1.5);
    b.prepare(1.5, 1.5);
    CHECK(b.distance(0.0, 0.35) > a.distance(0.0, 0.35) + 0.2);
    CHECK(b.distance(1.5, 0.9) == Approx(a.distance(1.5, 0.9)).margin(1e-9));

    // A wall across the whole floor with a 0.6 m gap: the gap's middle is outside the inflation, all of it
    // within the clearance. The way goes through the gap, at three times the cost where it is within 0.5 m
    // of the wall's ends (|x| < 0.45 on y = 0): 1.1 m free + 3 x 0.9 m = 3.8 m, against 2 m without.
    const std::vector<WorkspaceObstacle> walls{box(0.1, 1.7, 0.5, 0.0, 1.15, 0.25),
                                               box(0.1, 1.7, 0.5, 0.0, -1.15, 0.25)};
    FloorDistanceField c(walls, plain), d(walls, careful);
    c.prepare(1.0, 0.0);
    d.prepare(1.0, 0.0);
    CHECK(c.distance(-1.0, 0.0) == Approx(2.0).margin(0.1));
    CHECK(d.distance(-1.0, 0.0) == Approx(3.8).margin(0.25));
}

TEST_CASE("FloorDistanceField rejects bad settings", "[roots][floor]")
{
    FloorFieldSettings s = settings();
    s.cellSize = 0.0;
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
    s = settings();
    s.zMax = s.zMin;
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
    s = settings();
    s.bounds = Eigen::AlignedBox2d();
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
    s = settings();
    s.clearance = std::nan("");
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
    s = settings();
    s.nearFactor = 0.5;
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
    s.nearFactor = FloorDistanceField::OCCUPIED_FACTOR + 1.0;
    CHECK_THROWS_AS(FloorDistanceField({}, s), InputError);
}
