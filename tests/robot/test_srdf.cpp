// SRDF groups (chain, joint, link, nested group), disabled pairs, and the messages for bad SRDF input.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <catch2/catch.hpp>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
    // A branching tree: base - j1 - l1 - j2 - l2 - j3(fixed) - l3 ; l1 - jb - branch
    const std::string tree = urdf(R"(
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="branch"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/></joint>
  <joint name="jb" type="prismatic"><parent link="l1"/><child link="branch"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>)");

    std::shared_ptr<const RobotModel> withSrdf(const std::string& srdfBody)
    {
        return RobotModel::fromStrings(tree, "<robot name=\"t\">" + srdfBody + "</robot>", PackageResolver(),
                                       ".");
    }
}  // namespace

TEST_CASE("SRDF groups from chains, joints, links and nested groups", "[robot][srdf]")
{
    const auto model = withSrdf(R"(
  <group name="chain"><chain base_link="base" tip_link="l3"/></group>
  <group name="joints"><joint name="jb"/><joint name="j1"/></group>
  <group name="links"><link name="l2"/></group>
  <group name="nested"><group name="links"/><joint name="jb"/></group>
  <group name="outer"><group name="nested"/></group>)");
    CHECK(model->groupNames() == std::vector<std::string>{"chain", "joints", "links", "nested", "outer"});
    const int j1 = model->variableIndex("j1"), j2 = model->variableIndex("j2"),
              jb = model->variableIndex("jb");

    const PlanningGroup& chain = model->group("chain");
    CHECK(chain.jointNames == std::vector<std::string>{"j1", "j2", "j3"});
    CHECK(chain.variables == std::vector<int>{j1, j2});
    CHECK(chain.baseLink == "base");
    CHECK(chain.tipLink == "l3");

    const PlanningGroup& joints = model->group("joints");  // kinematic order, not file order
    CHECK(joints.variables == std::vector<int>{j1, jb});
    CHECK(joints.tipLink == "branch");

    CHECK(model->group("links").jointNames == std::vector<std::string>{"j2"});
    CHECK(model->group("links").baseLink == "l1");
    CHECK(model->group("links").tipLink == "l2");
    const std::vector<int> nestedVariables{j2, jb};
    CHECK(model->group("nested").variables == nestedVariables);
    CHECK(model->group("outer").variables == nestedVariables);
    CHECK(model->hasGroup("outer"));
    CHECK_FALSE(model->hasGroup("inner"));
    CHECK_THROWS_WITH(model->group("inner"), Catch::Contains("group 'inner'"));
}

TEST_CASE("A group holding MoveIt's virtual joint (PR2's base group) loads without it", "[robot][srdf]")
{
    const auto model = withSrdf(R"(
  <virtual_joint name="world_joint" type="planar" parent_frame="odom_combined" child_link="base"/>
  <group name="base"><joint name="world_joint"/></group>
  <group name="arm_and_base"><joint name="world_joint"/><joint name="j1"/><joint name="j2"/></group>
  <group_state name="home" group="arm_and_base"><joint name="j1" value="0"/></group_state>
  <end_effector name="tip" parent_link="l2" group="base"/>
  <passive_joint name="jb"/>)");
    CHECK(model->group("base").variables.empty());
    CHECK(model->group("arm_and_base").jointNames == std::vector<std::string>{"j1", "j2"});
    // A joint that is neither in the URDF nor virtual is still an error.
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><joint name="world_joint"/></group>)"),
                      Catch::Contains("unknown joint 'world_joint'"));
}

TEST_CASE("Bad SRDF input throws InputError naming the element", "[robot][srdf][errors]")
{
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><joint name="ghost"/></group>)"),
                      Catch::Contains("group 'g' <joint>: unknown joint 'ghost'"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><chain base_link="base" tip_link="nowhere"/></group>)"),
                      Catch::Contains("group 'g' <chain> tip_link: unknown link 'nowhere'"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><chain base_link="l2" tip_link="branch"/></group>)"),
                      Catch::Contains("is not below base link 'l2'"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><link name="nolink"/></group>)"),
                      Catch::Contains("unknown link 'nolink'"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><group name="h"/></group>)"),
                      Catch::Contains("unknown group 'h'"));
    CHECK_THROWS_WITH(
        withSrdf(R"(<group name="g"><group name="h"/></group><group name="h"><group name="g"/></group>)"),
        Catch::Contains("includes itself"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"/><group name="g"/>)"), Catch::Contains("defined twice"));
    CHECK_THROWS_WITH(withSrdf(R"(<disable_collisions link1="l1" link2="ghost"/>)"),
                      Catch::Contains("<disable_collisions> link2: unknown link 'ghost'"));
    CHECK_THROWS_WITH(withSrdf(R"(<group name="g"><joint/></group>)"),
                      Catch::Contains("missing attribute 'name'"));

    const std::string dir = scratchDir("srdf_errors");
    const std::string urdfPath = writeFile(dir, "t.urdf", tree);
    const std::string srdfPath =
        writeFile(dir, "t.srdf", "<robot name=\"t\">\n<group name=\"g\">\n</robot>\n");
    CHECK_THROWS_WITH(RobotModel::load(urdfPath, srdfPath),
                      Catch::Contains(srdfPath + ":") && Catch::Contains("malformed XML"));
    CHECK_THROWS_WITH(RobotModel::load(urdfPath, dir + "/none.srdf"), Catch::Contains(dir + "/none.srdf"));
    const std::string badJoint =
        writeFile(dir, "j.srdf", "<robot name=\"t\"><group name=\"g\"><joint name=\"x\"/></group></robot>");
    CHECK_THROWS_WITH(RobotModel::load(urdfPath, badJoint), Catch::StartsWith(badJoint + ": group 'g'"));
}
