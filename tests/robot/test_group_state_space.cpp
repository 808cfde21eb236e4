// OMPL state spaces of planning groups and the mapping to full robot positions.

#include <catch2/catch.hpp>
#include <cmath>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/GroupStateSpace.h>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;
namespace ob = ompl::base;

TEST_CASE("Panda arm group gives a plain RealVectorStateSpace with the joint limits", "[robot][space]")
{
    const auto model = RobotModel::load(robotsDir() + "/panda/panda.urdf", robotsDir() + "/panda/panda.srdf");
    const PlanningGroup& arm = model->group("panda_arm");
    const ob::StateSpacePtr space = makeGroupStateSpace(*model, arm);
    const auto* vector = dynamic_cast<const ob::RealVectorStateSpace*>(space.get());
    REQUIRE(vector != nullptr);
    REQUIRE(space->getDimension() == 7);
    CHECK(vector->getBounds().low[3] == -3.0718);
    CHECK(vector->getBounds().high[5] == 3.7525);
    CHECK(vector->getDimensionName(6) == "panda_joint7");
    CHECK(space->getName() == "panda_arm");

    // Joints outside the group (the fingers) keep their fixed values.
    std::vector<double> fixed = model->defaultPositions();
    fixed[model->variableIndex("panda_finger_joint1")] = 0.035;
    GroupStateMapping mapping(model, arm, fixed);
    ob::ScopedState<> state(space);
    for (int i = 0; i < 7; ++i)
        state[i] = 0.1 * (i + 1);
    std::vector<double> full(model->variableCount(), -9.0);
    mapping.toFull(*space, state.get(), full.data());
    for (int i = 0; i < 7; ++i)
        CHECK(full[model->variableIndex("panda_joint" + std::to_string(i + 1))] == Approx(0.1 * (i + 1)));
    CHECK(full[model->variableIndex("panda_finger_joint1")] == 0.035);

    ob::ScopedState<> back(space);
    mapping.fromFull(*space, full.data(), back.get());
    CHECK(space->equalStates(back.get(), state.get()));
}

TEST_CASE("Mobile manipulator group: RealVector and SO2 parts in group order", "[robot][space]")
{
    const auto model = RobotModel::load(robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                        robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
    const PlanningGroup& group = model->group("mobile_manipulator");
    REQUIRE(group.variables.size() == 9);
    CHECK(model->variableNames()[group.variables[2]] == "base_theta");
    const ob::StateSpacePtr space = makeGroupStateSpace(*model, group);
    auto* compound = dynamic_cast<ob::CompoundStateSpace*>(space.get());
    REQUIRE(compound != nullptr);
    REQUIRE(compound->getSubspaceCount() == 3);  // (x, y), theta, six arm joints
    CHECK(compound->getSubspace(0)->getDimension() == 2);
    CHECK(dynamic_cast<ob::SO2StateSpace*>(compound->getSubspace(1).get()) != nullptr);
    CHECK(compound->getSubspace(2)->getDimension() == 6);
    CHECK(space->getDimension() == 9);

    GroupStateMapping mapping(model, group, model->defaultPositions());
    std::vector<double> full(9);
    for (int i = 0; i < 9; ++i)
        full[group.variables[i]] = 0.1 * (i + 1);
    full[group.variables[2]] = 3 * M_PI / 2;  // wraps to -pi/2 in SO2
    ob::ScopedState<> state(space);
    mapping.fromFull(*space, full.data(), state.get());
    std::vector<double> reals;
    space->copyToReals(reals, state.get());
    REQUIRE(reals.size() == 9);
    for (int i = 0; i < 9; ++i)
        CHECK(reals[i] == Approx(i == 2 ? -M_PI / 2 : 0.1 * (i + 1)));
    CHECK(space->satisfiesBounds(state.get()));

    std::vector<double> back(9, 0.0);
    mapping.toFull(*space, state.get(), back.data());
    CHECK(back[group.variables[2]] == Approx(-M_PI / 2));
    CHECK(back[group.variables[8]] == Approx(0.9));

    const ob::StateSpacePtr base = makeGroupStateSpace(*model, model->group("base"));
    CHECK(base->getDimension() == 3);
    const ob::StateSpacePtr arm = makeGroupStateSpace(*model, model->group("ur_arm"));
    CHECK(dynamic_cast<ob::RealVectorStateSpace*>(arm.get()) != nullptr);
}

TEST_CASE("Group state spaces reject what they cannot represent", "[robot][space][errors]")
{
    const auto model =
        RobotModel::fromStrings(urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>
  <joint name="flat" type="planar"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/></joint>)"),
                                R"(<robot name="t"><group name="free"><joint name="free"/></group>
  <group name="flat"><joint name="flat"/></group></robot>)",
                                PackageResolver(), ".");
    CHECK_THROWS_WITH(makeGroupStateSpace(*model, model->group("free")), Catch::Contains("floating"));
    CHECK_THROWS_WITH(makeGroupStateSpace(*model, model->group("flat")), Catch::Contains("flat/x"));
    CHECK_THROWS_AS(GroupStateMapping(model, model->group("flat"), {}), InputError);
}

TEST_CASE("Joint names with slashes and continuous joints between bounded ones", "[robot][space]")
{
    const auto model =
        RobotModel::fromStrings(urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="arm/j1" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="arm/j2" type="continuous"><parent link="b"/><child link="c"/></joint>
  <joint name="arm/j3" type="prismatic"><parent link="c"/><child link="d"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>)"),
                                R"(<robot name="t"><group name="arm"><chain base_link="a" tip_link="d"/>
  </group></robot>)",
                                PackageResolver(), ".");
    const auto space = makeGroupStateSpace(*model, model->group("arm"));
    auto* compound = dynamic_cast<ob::CompoundStateSpace*>(space.get());
    REQUIRE(compound != nullptr);
    CHECK(compound->getSubspaceCount() == 3);
    GroupStateMapping mapping(model, model->group("arm"), model->defaultPositions());
    const std::vector<double> full{0.5, -2.0, 0.25};
    ob::ScopedState<> state(space);
    mapping.fromFull(*space, full.data(), state.get());
    std::vector<double> reals;
    space->copyToReals(reals, state.get());
    CHECK(reals == full);
}
