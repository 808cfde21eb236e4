// The closed-form box distances that certified motions use near contact (BoxDistance.h): exact answers on
// small cases, and against FCL's GJK distance and dense sampling on random boxes a planar base can meet.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "../../src/scene/BoxDistance.h"

using namespace ompl_mgs;

namespace
{
    OrientedBox box(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& half)
    {
        return {rotation, centre, half};
    }

    Eigen::Matrix3d yaw(double angle)
    {
        return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }

    /// FCL's distance between the two boxes (GJK: can overstate by its tolerance, never by more).
    double fclDistance(const OrientedBox& a, const OrientedBox& b)
    {
        const auto place = [](const OrientedBox& x)
        {
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.linear() = x.rotation;
            pose.translation() = x.centre;
            return pose;
        };
        const fcl::Boxd ga(2.0 * a.half), gb(2.0 * b.half);
        fcl::DistanceRequestd request;
        request.enable_nearest_points = false;
        request.gjk_solver_type = fcl::GST_LIBCCD;
        fcl::DistanceResultd result;
        return fcl::distance(&ga, place(a), &gb, place(b), request, result);
    }
}  // namespace

TEST_CASE("box to box: exact answers for boxes that share an axis")
{
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const OrientedBox unit = box(I, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5));
    // Apart along x by 1 and along y by 2 (corner to corner): sqrt(5).
    REQUIRE(boxBoxDistance(unit, box(I, {2.0, 3.0, 0.0}, Eigen::Vector3d::Constant(0.5))).has_value());
    CHECK(*boxBoxDistance(unit, box(I, {2.0, 3.0, 0.0}, Eigen::Vector3d::Constant(0.5))) ==
          Approx(std::sqrt(5.0)).margin(1e-8));
    // Overlapping across z, apart along it by 0.25.
    CHECK(*boxBoxDistance(unit, box(yaw(0.7), {0.2, 0.1, 1.0}, {0.3, 0.2, 0.25})) ==
          Approx(0.25).margin(1e-8));
    // Overlapping: 0.
    CHECK(*boxBoxDistance(unit, box(yaw(0.3), {0.6, 0.0, 0.0}, {0.3, 0.3, 0.3})) == 0.0);
    // A base turned by 45 degrees whose corner points at a wall: the corner is 0.5 * sqrt(2) from its centre.
    const OrientedBox wall = box(I, {2.0, 0.0, 0.0}, {0.5, 3.0, 1.0});
    CHECK(*boxBoxDistance(box(yaw(M_PI / 4), Eigen::Vector3d::Zero(), {0.5, 0.5, 0.2}), wall) ==
          Approx(1.5 - 0.5 * std::sqrt(2.0)).margin(1e-8));
    // The shared axis need not be z: both turned about x.
    const Eigen::Matrix3d roll = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
    CHECK(*boxBoxDistance(box(roll, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5)),
                          box(roll, {3.0, 0.0, 0.0}, Eigen::Vector3d::Constant(0.5))) ==
          Approx(2.0).margin(1e-8));
    // No shared axis: no closed form.
    const Eigen::Matrix3d tilted =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    CHECK_FALSE(
        boxBoxDistance(unit, box(tilted, {3.0, 0.0, 0.0}, Eigen::Vector3d::Constant(0.5))).has_value());
}

TEST_CASE("box to box: FCL's distance on random upright boxes, never above it")
{
    std::mt19937 engine(3);
    std::uniform_real_distribution<double> position(-1.5, 1.5), size(0.02, 0.8), angle(-M_PI, M_PI);
    int apart = 0;
    for (int k = 0; k < 3000; ++k)
    {
        // A chassis turned about z against an upright obstacle, itself turned or not.
        const OrientedBox a = box(yaw(angle(engine)), {position(engine), position(engine), 0.2},
                                  {size(engine), size(engine), 0.15});
        const OrientedBox b = box(k % 2 ? yaw(angle(engine)) : Eigen::Matrix3d::Identity(),
                                  {position(engine), position(engine), position(engine)},
                                  {size(engine), size(engine), size(engine)});
        const std::optional<double> d = boxBoxDistance(a, b);
        REQUIRE(d.has_value());
        const double reference = fclDistance(a, b);
        if (reference <= 0.0)
        {
            CHECK(*d == 0.0);
            continue;
        }
        ++apart;
        CHECK(*d <= reference + 1e-9);
        CHECK(*d >= reference - 1e-6);
    }
    CHECK(apart > 1000);
}

TEST_CASE("capsules and spheres against a box: a lower bound within micrometres of sampling")
{
    std::mt19937 engine(5);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    const OrientedBox chassis =
        box(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()).toRotationMatrix(),
            {0.05, -0.02, 0.1}, {0.48, 0.4, 0.14});
    for (int k = 0; k < 500; ++k)
    {
        const Eigen::Vector3d a(u(engine), u(engine), u(engine) + 0.4);
        const Eigen::Vector3d b =
            k % 5 ? Eigen::Vector3d(a + 0.5 * Eigen::Vector3d(u(engine), u(engine), u(engine))) : a;
        const double r = 0.05;
        double sampled = std::numeric_limits<double>::infinity();
        const int n = 20000;
        for (int i = 0; i <= n; ++i)
            sampled =
                std::min(sampled, boxPointDistance(chassis, a + (b - a) * (static_cast<double>(i) / n)) - r);
        const double d = segmentBoxDistance(chassis, a, b, r);
        CHECK(d <= sampled + 1e-12);
        CHECK(d >= sampled - (b - a).norm() / n - 1e-8);
    }
}

TEST_CASE("box shapes of FCL geometry")
{
    const BoxShape shape =
        boxShapeOf(fcl::Boxd(0.96, 0.8, 0.28), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.16)));
    REQUIRE(shape.valid);
    CHECK((shape.half - Eigen::Vector3d(0.48, 0.4, 0.14)).norm() < 1e-15);
    const OrientedBox placed = shape.placed(Eigen::Isometry3d(Eigen::Translation3d(1, 2, 0)));
    CHECK((placed.centre - Eigen::Vector3d(1, 2, 0.16)).norm() < 1e-15);
    CHECK_FALSE(boxShapeOf(fcl::Sphered(0.1), Eigen::Isometry3d::Identity()).valid);
}
