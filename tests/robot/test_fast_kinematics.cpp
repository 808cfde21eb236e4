// The cover checker's forward kinematics: the model's poses up to rounding, on every shipped robot and on
// joints of every kind (mimic, prismatic, planar, off-z axes).

#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/robot/FastKinematics.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <catch2/catch.hpp>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;

TEST_CASE("fastSinCos matches std::sin and std::cos to 1e-15", "[robot][kinematics]")
{
    std::mt19937 engine(1);
    for (int i = 0; i < 200000; ++i)
    {
        const double x = -40.0 + 80.0 * uniformUnit(engine);
        double s = 0.0, c = 0.0;
        fastSinCos(x, s, c);
        REQUIRE(std::abs(s - std::sin(x)) < 1e-15);
        REQUIRE(std::abs(c - std::cos(x)) < 1e-15);
    }
}

TEST_CASE("FastKinematics gives the model's link poses to 1e-12", "[robot][kinematics]")
{
    const std::string dir = ompl_mgs_test::robotsDir();
    PackageResolver packages;
    packages.addPackage("panda", dir + "/panda");
    std::vector<std::shared_ptr<const RobotModel>> robots{
        RobotModel::load(dir + "/panda/panda.urdf", dir + "/panda/panda.srdf", packages),
        RobotModel::load(dir + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                         dir + "/ridgeback_ur10e/ridgeback_ur10e.srdf", packages),
        RobotModel::load(dir + "/planar_arm/planar_arm.urdf", dir + "/planar_arm/planar_arm.srdf", packages)};
    // Every joint kind, off-z axes and a mimic of a mimic.
    robots.push_back(RobotModel::fromStrings(ompl_mgs_test::urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/><link name="f"/>
  <joint name="plane" type="planar"><parent link="a"/><child link="b"/><origin xyz="0.1 0 0.2" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="tilt" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0.3 0" rpy="0.4 0 0"/>
    <axis xyz="1 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="c"/><child link="d"/><origin xyz="0.2 0 0"/>
    <axis xyz="0 1 1"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="copy" type="revolute"><parent link="d"/><child link="e"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/><mimic joint="tilt" multiplier="-2" offset="0.3"/></joint>
  <joint name="copy2" type="continuous"><parent link="e"/><child link="f"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/><mimic joint="copy" multiplier="0.5" offset="-0.1"/></joint>)"),
                                             "", PackageResolver(), "."));
    std::mt19937 engine(2);
    for (const auto& robot : robots)
    {
        const FastKinematics fast(*robot);
        std::vector<Eigen::Isometry3d> expected(robot->linkCount()), got(robot->linkCount());
        for (int i = 0; i < 2000; ++i)
        {
            std::vector<double> q(robot->variableCount());
            for (std::size_t v = 0; v < q.size(); ++v)
            {
                const double lo = std::isfinite(robot->variableLower(v)) ? robot->variableLower(v) : -3.0;
                const double hi = std::isfinite(robot->variableUpper(v)) ? robot->variableUpper(v) : 3.0;
                q[v] = lo + (hi - lo) * uniformUnit(engine);
            }
            robot->forwardKinematics(q.data(), expected.data());
            fast.compute(q.data(), got.data());
            for (std::size_t l = 0; l < robot->linkCount(); ++l)
            {
                INFO(robot->name() << " " << robot->linkName(l));
                REQUIRE((got[l].matrix() - expected[l].matrix()).cwiseAbs().maxCoeff() < 1e-12);
            }
        }
    }
}
