// findPlanarBase: the Ridgeback's x and y joints and footprint are found from its URDF; an arm has no base.
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/PlanarBase.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "RobotTestFiles.h"

using namespace ompl_mgs;
using ompl_mgs_test::robotsDir;

TEST_CASE("The Ridgeback + UR10e's planar base: x and y variables, footprint and height band",
          "[robot][base]")
{
    const auto robot = RobotModel::load(robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                        robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
    for (const std::string& name : robot->groupNames())
    {
        const PlanningGroup& group = robot->group(name);
        const auto base = findPlanarBase(*robot, group);
        const bool hasBaseJoints =
            std::find(group.jointNames.begin(), group.jointNames.end(), "base_x") != group.jointNames.end();
        INFO("group " << name);
        CHECK(base.has_value() == hasBaseJoints);
        if (!base)
            continue;
        CHECK(robot->variableNames()[static_cast<std::size_t>(group.variables[base->xVariable])] == "base_x");
        CHECK(robot->variableNames()[static_cast<std::size_t>(group.variables[base->yVariable])] == "base_y");
        // The published footprint 0.96 x 0.793 m, centred: the inscribed radius is half the width; the body
        // rises from 2 cm to the top plate at 0.296 m (docs/robots.md); the arm's mount may add to the top.
        CHECK(base->inscribedRadius == Approx(0.793 / 2).margin(0.02));
        CHECK(base->circumscribedRadius == Approx(std::hypot(0.96 / 2, 0.793 / 2)).margin(0.02));
        CHECK(base->zMin == Approx(0.02).margin(1e-6));
        CHECK(base->zMax >= 0.296 - 1e-6);
        CHECK(base->xLower == Approx(-5.0));
        CHECK(base->yUpper == Approx(5.0));
    }
}

TEST_CASE("An arm on a fixed base has no planar base", "[robot][base]")
{
    const auto robot = RobotModel::load(robotsDir() + "/panda/panda.urdf", robotsDir() + "/panda/panda.srdf");
    for (const std::string& name : robot->groupNames())
        CHECK_FALSE(findPlanarBase(*robot, robot->group(name)).has_value());
}

TEST_CASE("A planar joint is a base; a prismatic joint along z is not", "[robot][base]")
{
    const std::string body = R"(
  <link name="world"/>
  <link name="base"><collision><geometry><box size="0.6 0.4 0.2"/></geometry><origin xyz="0 0 0.1"/></collision></link>
  <link name="lift"/>
  <joint name="drive" type="planar"><parent link="world"/><child link="base"/><axis xyz="0 0 1"/></joint>
  <joint name="z" type="prismatic"><parent link="base"/><child link="lift"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>)";
    const std::string srdf = R"(<robot name="test_robot">
  <group name="all"><joint name="drive"/><joint name="z"/></group>
  <group name="lift"><joint name="z"/></group>
</robot>)";
    const auto robot = RobotModel::fromStrings(ompl_mgs_test::urdf(body), srdf, PackageResolver(), ".");
    const auto base = findPlanarBase(*robot, robot->group("all"));
    REQUIRE(base.has_value());
    CHECK(base->xVariable == 0);
    CHECK(base->yVariable == 1);
    CHECK(base->inscribedRadius == Approx(0.2));
    CHECK(base->zMin == Approx(0.0).margin(1e-9));
    CHECK(base->zMax == Approx(0.2));
    CHECK_FALSE(findPlanarBase(*robot, robot->group("lift")).has_value());
}

TEST_CASE("robotTop: the highest point of the robot's shapes at given positions", "[robot][base]")
{
    // A 0.2 m cube 0.5 m up a vertical slider, and a sphere of radius 0.1 on a 0.8 m arm that swings up.
    const std::string urdf = R"(<robot name="top">
      <link name="world"/>
      <link name="slider"><collision><origin xyz="0 0 0.5"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
      <link name="arm"><collision><origin xyz="0.8 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
      <joint name="lift" type="prismatic"><parent link="world"/><child link="slider"/><axis xyz="0 0 1"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
      <joint name="swing" type="revolute"><parent link="slider"/><child link="arm"/><axis xyz="0 -1 0"/>
        <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
    </robot>)";
    const auto robot = RobotModel::fromStrings(urdf, "", PackageResolver(), ".");
    const int lift = robot->variableIndex("lift"), swing = robot->variableIndex("swing");
    REQUIRE(lift >= 0);
    REQUIRE(swing >= 0);
    std::vector<double> q(2, 0.0);
    CHECK(robotTop(*robot, q) == Approx(0.6));  // the cube's top; the sphere reaches 0.1
    q[static_cast<std::size_t>(lift)] = 0.25;
    CHECK(robotTop(*robot, q) == Approx(0.85));
    // Swung straight up: the sphere reaches 0.25 + 0.8 + 0.1.
    q[static_cast<std::size_t>(swing)] = 1.5707963267948966;
    CHECK(robotTop(*robot, q) == Approx(1.15).margin(1e-9));
    CHECK_THROWS_AS(robotTop(*robot, std::vector<double>(3, 0.0)), InputError);
}

TEST_CASE("robotTop of tilted shapes: exact, not their bounding boxes' corners", "[robot][base]")
{
    // Each shape alone on a fixed link, centred at z = 1 and tilted 30 degrees about x.
    const double tilt = 0.5235987755982988, c = std::cos(tilt), s = std::sin(tilt);
    const auto topOf = [](const std::string& geometry)
    {
        const std::string urdf = R"(<robot name="tilt"><link name="world"/>
          <link name="body"><collision><origin xyz="0 0 1" rpy="0.5235987755982988 0 0"/><geometry>)" +
                                 geometry + R"(</geometry></collision></link>
          <joint name="fix" type="fixed"><parent link="world"/><child link="body"/></joint></robot>)";
        const auto robot = RobotModel::fromStrings(urdf, "", PackageResolver(), ".");
        return robotTop(*robot, {});
    };
    // A box 0.2 x 0.4 x 0.6: half its y and z sides along the tilted axes.
    CHECK(topOf(R"(<box size="0.2 0.4 0.6"/>)") == Approx(1.0 + 0.2 * s + 0.3 * c));
    // A cylinder r 0.1, length 0.6: half its length along the axis plus the rim.
    CHECK(topOf(R"(<cylinder radius="0.1" length="0.6"/>)") == Approx(1.0 + 0.3 * c + 0.1 * s));
    CHECK(topOf(R"(<capsule radius="0.1" length="0.6"/>)") == Approx(1.0 + 0.3 * c + 0.1));
    CHECK(topOf(R"(<sphere radius="0.25"/>)") == Approx(1.25));
}
