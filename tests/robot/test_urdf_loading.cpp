// URDF reading: joint types, limits, link tree, and the messages for malformed input.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "robot/RobotTestFiles.h"
#include "support/InputErrorOf.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;
using ompl_mgs::test::inputErrorOf;

namespace
{
    const char* const twoJoints = R"(
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
  <joint name="rev" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 2"/>
    <limit lower="-1.5" upper="2" effort="10" velocity="1.25"/></joint>
  <joint name="cont" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 1"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="l3"/></joint>)";

    bool contains(const std::string& text, const std::string& part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

TEST_CASE("URDF joints, variables and limits", "[robot][urdf]")
{
    const auto model = RobotModel::fromStrings(urdf(twoJoints, "two"), "", PackageResolver(), ".");
    CHECK(model->name() == "two");
    REQUIRE(model->linkCount() == 4);
    CHECK(model->linkName(0) == "base");
    REQUIRE(model->jointCount() == 3);
    REQUIRE(model->variableCount() == 2);
    CHECK(model->variableNames() == std::vector<std::string>{"rev", "cont"});
    CHECK(model->variableIndex("cont") == 1);
    CHECK(model->variableIndex("fix") == -1);
    CHECK(model->variableLower(0) == -1.5);
    CHECK(model->variableUpper(0) == 2);
    CHECK(model->variableBounded(0));
    CHECK_FALSE(model->variableBounded(1));
    CHECK(model->variableIsAngle(1));
    CHECK(model->maxVelocity(0) == 1.25);
    CHECK(model->maxVelocity(1) == 0);  // no <limit>
    CHECK(model->defaultPositions() == std::vector<double>{0.0, 0.0});

    const Joint& rev = model->joint(model->jointIndex("rev"));
    CHECK(rev.type == JointType::Revolute);
    CHECK(rev.axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
    CHECK(rev.firstVariable == 0);
    CHECK(rev.variableCount == 1);
    const Joint& fix = model->joint(model->jointIndex("fix"));
    CHECK(fix.type == JointType::Fixed);
    CHECK(fix.firstVariable == -1);
    CHECK(model->linkName(fix.parentLink) == "l2");
    CHECK(model->linkName(fix.childLink) == "l3");
    CHECK(model->joint(model->jointIndex("cont")).origin.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
    CHECK(model->jointIndex("nope") == -1);
    CHECK(model->linkIndex("nope") == -1);
}

TEST_CASE("Default positions are zero clamped into the limits", "[robot][urdf]")
{
    const auto model = RobotModel::fromStrings(urdf(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="0.2" upper="0.5" effort="1" velocity="1"/></joint>)"),
                                               "", PackageResolver(), ".");
    CHECK(model->defaultPositions() == std::vector<double>{0.2});
}

TEST_CASE("Malformed URDF input throws InputError naming file and element", "[robot][urdf][errors]")
{
    const std::string dir = scratchDir("urdf_errors");
    auto load = [&](const std::string& name, const std::string& text)
    {
        const std::string path = writeFile(dir, name, text);
        return inputErrorOf([&] { RobotModel::load(path, ""); });
    };

    CHECK(
        contains(inputErrorOf([&] { RobotModel::load(dir + "/missing.urdf", ""); }), dir + "/missing.urdf"));
    const std::string malformed = load("malformed.urdf", "<robot name=\"x\">\n<link name=\"a\">\n</robot>");
    CHECK(contains(malformed, dir + "/malformed.urdf:"));
    CHECK(contains(malformed, "malformed XML"));
    CHECK(contains(load("norobot.urdf", "<robo/>"), "no <robot> element"));

    const std::string nanOrigin = load("nan.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 nan 0"/></joint>)"));
    CHECK(contains(nanOrigin, dir + "/nan.urdf: joint 'j' origin xyz"));
    const std::string nanLimit = load("nanlimit.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="NaN" effort="1" velocity="1"/></joint>)"));
    CHECK(contains(nanLimit, "joint 'j' limit upper"));
    CHECK(contains(load("badnumber.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0"/></joint>)")),
                   "expected 3 numbers"));
    CHECK(contains(load("unknownlink.urdf", urdf(R"(<link name="a"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="zz"/></joint>)")),
                   "joint 'j' <child>: unknown link 'zz'"));
    CHECK(contains(load("tworoots.urdf", urdf(R"(<link name="a"/><link name="b"/>)")),
                   "one root, found 'a', 'b'"));
    CHECK(contains(load("twoparents.urdf", urdf(R"(<link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="fixed"><parent link="a"/><child link="c"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>)")),
                   "already has parent joint"));
    CHECK(contains(load("duplicate.urdf", urdf(R"(<link name="a"/><link name="a"/>)")),
                   "link 'a': link defined twice"));
    CHECK(contains(load("nolimit.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint>)")),
                   dir + "/nolimit.urdf: joint 'j': a revolute joint needs <limit"));
    CHECK(contains(load("reversed.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="1" upper="0" effort="1" velocity="1"/></joint>)")),
                   "joint 'j' limit: lower is above upper"));
    CHECK(contains(load("badmimic.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="ghost"/></joint>)")),
                   "joint 'j' mimic: unknown joint 'ghost'"));
    CHECK(contains(load("zeroaxis.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>)")),
                   "axis is zero"));
    // A cycle beside the tree: one root, one parent per link (found by fuzz_robot: urdfdom leaked it).
    CHECK(contains(
        load("cycle.urdf", urdf(R"(<link name="root"/><link name="a"/><link name="b"/><link name="c"/>
  <joint name="ra" type="fixed"><parent link="root"/><child link="a"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint>)")),
        "closes a cycle of links through"));
    // A name urdfdom's parser reads differently (found by fuzz_robot: a byte that is not UTF-8).
    CHECK(contains(load("badname.urdf", urdf("<link name=\"bas\xee\x6e>x\"/>")),
                   "<link> name: a name must be"));
    CHECK(contains(load("tabname.urdf", urdf("<link name=\"a\tb\"/>")), "<link> name: a name must be"));
    CHECK(contains(load("badtype.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint>)")),
                   "joint 'j' type: unknown joint type 'hinge'"));
    CHECK(contains(load("twojoints.urdf", urdf(R"(<link name="a"/><link name="b"/><link name="c"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="j" type="fixed"><parent link="b"/><child link="c"/></joint>)")),
                   "joint 'j': joint defined twice"));
    CHECK(contains(load("noname.urdf", "<robot><link name=\"a\"/></robot>"),
                   "<robot>: missing attribute 'name'"));
    CHECK(contains(load("badcalibration.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/><calibration rising="up"/></joint>)")),
                   "joint 'j' calibration rising"));
    // What only urdfdom refuses comes back with urdfdom's own reason, on one line.
    const std::string noEffort = load("noeffort.urdf", urdf(R"(<link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint>)"));
    CHECK(contains(noEffort, dir + "/noeffort.urdf: urdfdom rejected the robot description: "));
    CHECK(noEffort.find('\n') == std::string::npos);
    CHECK(noEffort.size() >
          std::string(dir + "/noeffort.urdf: urdfdom rejected the robot description: ").size());
}

TEST_CASE("Hostile sizes: deep nesting and huge link counts are refused before they recurse",
          "[robot][urdf][errors]")
{
    // 200000 nested elements overflowed the stack of the recursive XML parser.
    std::string deep = "<robot name=\"deep\">";
    for (int i = 0; i < 200000; ++i)
        deep += "<a>";
    for (int i = 0; i < 200000; ++i)
        deep += "</a>";
    deep += "</robot>";
    CHECK_THROWS_WITH(RobotModel::fromStrings(deep, "", PackageResolver(), "."),
                      "URDF text: elements nested more than 64 deep");
    CHECK_THROWS_WITH(RobotModel::fromStrings(urdf("<link name=\"a\"/>"), deep, PackageResolver(), "."),
                      "SRDF text: elements nested more than 64 deep");
    // Quoted '>' and '/>' and comments do not count as nesting.
    const auto model = RobotModel::fromStrings(
        urdf("<!-- <a><a><a> --><link name=\"a>b/>\"/><link name=\"c\"/>"
             "<joint name=\"j\" type=\"fixed\"><parent link=\"a>b/>\"/><child link=\"c\"/></joint>"),
        "", PackageResolver(), ".");
    CHECK(model->linkIndex("a>b/>") == 0);
    // A chain of links is built recursively: more links than any robot has are refused.
    std::string chain = "<link name=\"l0\"/>";
    for (int i = 1; i <= 1000; ++i)
        chain += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
                 "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" +
                 std::to_string(i) + "\"/></joint>";
    CHECK_THROWS_WITH(RobotModel::fromStrings(urdf(chain), "", PackageResolver(), "."),
                      Catch::Contains("more than 1000 links"));
}

TEST_CASE("What a fixed or floating joint's axis says is ignored, as urdfdom does", "[robot][urdf]")
{
    // franka_description's panda_joint8 has <axis xyz="0 0 0"/>; urdfdom does not read the axis of fixed or
    // floating joints at all, so neither a zero nor a malformed one there is an error.
    const auto model = RobotModel::fromStrings(urdf(R"(<link name="a"/><link name="b"/><link name="c"/>
  <joint name="flange" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 0.107"/>
    <axis xyz="0 0 0"/></joint>
  <joint name="free" type="floating"><parent link="b"/><child link="c"/><axis xyz="not an axis"/></joint>)"),
                                               "", PackageResolver(), ".");
    CHECK(model->jointCount() == 2);
    CHECK(model->variableCount() == 7);
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    const std::vector<double> q = model->defaultPositions();
    model->forwardKinematics(q.data(), poses.data());
    CHECK(
        (poses[static_cast<std::size_t>(model->linkIndex("c"))].translation() - Eigen::Vector3d(0, 0, 0.107))
            .norm() < 1e-12);
}
