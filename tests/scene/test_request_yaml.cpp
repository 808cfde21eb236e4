// MoveIt motion plan request YAML: joint and pose goals, MotionBenchMaker layout, round trips, errors.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/RequestYaml.h>

#include <catch2/catch.hpp>

#include "YamlTestSupport.h"

using namespace ompl_mgs;

namespace
{
    std::string requestError(const std::string& text)
    {
        return test::inputErrorOf([&text] { parseMotionPlanRequest(text, "request0001.yaml"); });
    }

    const char* const jointRequest = R"(
group_name: panda_arm
allowed_planning_time: 5
planner_id: MGS
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2]
    position: [0.1, 0.2]
goal_constraints:
  - name: goal
    joint_constraints:
      - joint_name: panda_joint1
        position: 0.5
        tolerance_above: 0.001
        tolerance_below: 0.002
        weight: 1
      - {joint_name: panda_joint2, position: -0.5}
)";
}  // namespace

TEST_CASE("A joint-goal request reads to the expected data", "[scene][yaml]")
{
    const MotionPlanRequest request = parseMotionPlanRequest(jointRequest, "request0001.yaml");
    CHECK(request.groupName == "panda_arm");
    CHECK(request.allowedPlanningTime == 5.0);
    CHECK(request.plannerId == "MGS");
    CHECK(request.numPlanningAttempts == 2);
    CHECK(request.startState.positions == std::vector<double>{0.1, 0.2});
    REQUIRE(request.goals.size() == 1);
    const GoalConstraints& goal = request.goals[0];
    CHECK(goal.isJointGoal());
    CHECK_FALSE(goal.isPoseGoal());
    REQUIRE(goal.jointConstraints.size() == 2);
    CHECK(goal.jointConstraints[0].jointName == "panda_joint1");
    CHECK(goal.jointConstraints[0].position == 0.5);
    CHECK(goal.jointConstraints[0].toleranceAbove == 0.001);
    CHECK(goal.jointConstraints[0].toleranceBelow == 0.002);
    CHECK(goal.jointConstraints[1].toleranceAbove == 0.0);  // defaults
    CHECK(goal.jointConstraints[1].weight == 1.0);
}

TEST_CASE("A pose-goal request (MotionBenchMaker layout) reads to the expected data", "[scene][yaml]")
{
    const std::string text = R"(allowed_planning_time: 60
goal_constraints:
  - joint_constraints: []
    name: ""
    orientation_constraints:
      - absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.02
        absolute_z_axis_tolerance: 0.03
        header: {frame_id: panda_link0, seq: 0, stamp: {secs: 0, nsecs: 0}}
        link_name: panda_hand
        orientation: [0, 0, 0, 1]
        parameterization: 0
        weight: 1
    position_constraints:
      - constraint_region:
          meshes: []
          mesh_poses: []
          primitive_poses:
            - orientation: [0, 0, 0, 1]
              position: [0.5, 0.1, 0.4]
          primitives:
            - dimensions: [0.01]
              type: sphere
        header: {frame_id: panda_link0}
        link_name: panda_hand
        target_point_offset: [0, 0, 0.1]
        weight: 1
    visibility_constraints: []
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 1
path_constraints: {}
start_state:
  is_diff: false
  joint_state:
    name: [panda_joint1]
    position: [0.3]
workspace_parameters:
  header: {frame_id: panda_link0}
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
)";
    const MotionPlanRequest request = parseMotionPlanRequest(text, "request0001.yaml");
    CHECK(request.allowedPlanningTime == 60.0);
    REQUIRE(request.goals.size() == 1);
    const GoalConstraints& goal = request.goals[0];
    CHECK(goal.isPoseGoal());
    REQUIRE(goal.positionConstraints.size() == 1);
    const PositionConstraint& position = goal.positionConstraints[0];
    CHECK(position.frameId == "panda_link0");
    CHECK(position.linkName == "panda_hand");
    CHECK(position.targetPointOffset == Eigen::Vector3d(0, 0, 0.1));
    REQUIRE(position.regionPrimitives.size() == 1);
    CHECK(position.regionPrimitives[0].type == SolidPrimitive::Type::Sphere);
    CHECK(position.regionPrimitives[0].dimensions == std::vector<double>{0.01});
    CHECK(position.regionPoses[0].position == Eigen::Vector3d(0.5, 0.1, 0.4));
    REQUIRE(goal.orientationConstraints.size() == 1);
    const OrientationConstraint& orientation = goal.orientationConstraints[0];
    CHECK(orientation.absoluteXAxisTolerance == 0.01);
    CHECK(orientation.absoluteYAxisTolerance == 0.02);
    CHECK(orientation.absoluteZAxisTolerance == 0.03);
    CHECK(orientation.orientation.w() == 1.0);
}

TEST_CASE("Writing a request and reading it back gives the same request", "[scene][yaml]")
{
    MotionPlanRequest request = parseMotionPlanRequest(jointRequest, "request0001.yaml");
    GoalConstraints pose;
    pose.name = "pose goal";
    PositionConstraint position;
    position.frameId = "base";
    position.linkName = "tool";
    position.targetPointOffset = Eigen::Vector3d(0.01, 0.02, 1.0 / 3.0);
    position.regionPrimitives = {{SolidPrimitive::Type::Box, {0.01, 0.02, 0.03}}};
    Pose regionPose;
    regionPose.position = Eigen::Vector3d(0.4, -0.2, 0.7);
    regionPose.orientation = Eigen::Quaterniond(1, 2, 3, 4).normalized();
    position.regionPoses = {regionPose};
    position.weight = 0.5;
    pose.positionConstraints.push_back(position);
    OrientationConstraint orientation;
    orientation.linkName = "tool";
    orientation.orientation = Eigen::Quaterniond(0, 1, 0, 0);
    orientation.absoluteXAxisTolerance = 0.1;
    orientation.absoluteYAxisTolerance = 0.2;
    orientation.absoluteZAxisTolerance = 3.14159;
    pose.orientationConstraints.push_back(orientation);
    request.goals.push_back(pose);
    request.allowedPlanningTime = 2.5;

    const MotionPlanRequest back =
        test::checkTextRoundTrip(request, motionPlanRequestToYaml, parseMotionPlanRequest);
    REQUIRE(back.goals.size() == 2);
    CHECK(back.goals[1].isPoseGoal());
    test::checkFileRoundTrip(request, writeMotionPlanRequest, readMotionPlanRequest,
                             "test_scene_request_roundtrip.yaml");

    MotionPlanRequest changed = back;
    changed.goals[1].orientationConstraints[0].absoluteZAxisTolerance = 3.0;
    CHECK(changed != request);
}

TEST_CASE("Request errors name the file, the field and the problem", "[scene][yaml][errors]")
{
    test::checkBrokenFields(
        jointRequest,
        {{"position: 0.5", "position: .nan",
          "request0001.yaml: goal_constraints[0].joint_constraints[0].position: expected a finite number, "
          "got "
          "'.nan'"},
         {"position: [0.1, 0.2]", "position: [0.1]",
          "request0001.yaml: start_state.joint_state: name has 2 entries but position has 1"},
         {"- {joint_name: panda_joint2, ", "- {",
          "request0001.yaml: goal_constraints[0].joint_constraints[1].joint_name: missing field"},
         {"tolerance_above: 0.001", "tolerance_above: -1",
          "request0001.yaml: goal_constraints[0].joint_constraints[0].tolerance_above: must not be negative"},
         {"num_planning_attempts: 2", "num_planning_attempts: two",
          "request0001.yaml: num_planning_attempts: expected a whole number, got 'two'"},
         {"{joint_name: panda_joint2, position: -0.5}", "{joint_name: panda_joint1, position: -0.5}",
          "request0001.yaml: goal_constraints[0].joint_constraints[1].joint_name: joint 'panda_joint1' is "
          "constrained twice (also joint_constraints[0])"},
         {"allowed_planning_time: 5", "allowed_planning_time: 1e308",
          "request0001.yaml: allowed_planning_time: at most 86400 s, got 1e308"}},
        requestError);

    CHECK(requestError("goal_constraints:\n  - name: nothing\n") ==
          "request0001.yaml: goal_constraints[0]: a goal needs joint constraints or position/orientation "
          "constraints");
    CHECK(requestError("goal_constraints:\n  - orientation_constraints:\n      - link_name: hand\n"
                       "        orientation: [0, 0, 0, 0]\n") ==
          "request0001.yaml: goal_constraints[0].orientation_constraints[0].orientation: quaternion has zero "
          "length");
    CHECK(requestError("goal_constraints:\n  - position_constraints:\n      - link_name: hand\n"
                       "        constraint_region: {primitives: [{type: box, dimensions: [1, 1]}], "
                       "primitive_poses: []}\n") ==
          "request0001.yaml: goal_constraints[0].position_constraints[0].constraint_region.primitives[0]"
          ".dimensions: box needs 3 dimensions, got 2");
    CHECK(requestError("group_name: [a]\n") == "request0001.yaml: group_name: expected text, got a list");
    // Not UTF-8 (found by fuzz_request: our writer would have changed it).
    CHECK(requestError("planner_id: \"\xd5\xf5x\"\n") ==
          "request0001.yaml: planner_id: text is not valid UTF-8");
    CHECK(requestError("planner_id: \"\xc0\xaf\"\n") ==
          "request0001.yaml: planner_id: text is not valid UTF-8");
    CHECK(requestError("planner_id: \"\xc3\xa9t\xc3\xa9 \xe2\x82\xac\"\n") == "");
    CHECK(requestError("a: [1, 2\n").rfind("request0001.yaml: malformed YAML", 0) == 0);
    CHECK_THROWS_AS(readMotionPlanRequest("/nonexistent/request.yaml"), InputError);
}

TEST_CASE("The written request text is exactly MoveIt's layout", "[scene][yaml]")
{
    // Pins the writer byte for byte (field order, flow style, number text), not only its round trip.
    MotionPlanRequest request;
    request.groupName = "arm";
    request.startState.names = {"j1"};
    request.startState.positions = {0.25};
    GoalConstraints goal;
    goal.name = "g";
    JointConstraint joint;
    joint.jointName = "j1";
    joint.position = 0.5;
    joint.toleranceAbove = 0.01;
    goal.jointConstraints.push_back(joint);
    PositionConstraint position;
    position.frameId = "base";
    position.linkName = "tool";
    position.regionPrimitives = {{SolidPrimitive::Type::Sphere, {0.01}}};
    position.regionPoses = {Pose()};
    goal.positionConstraints.push_back(position);
    OrientationConstraint orientation;
    orientation.linkName = "tool";
    orientation.absoluteZAxisTolerance = 0.1;
    goal.orientationConstraints.push_back(orientation);
    request.goals.push_back(goal);
    request.allowedPlanningTime = 2.5;
    request.plannerId = "MGS";
    request.numPlanningAttempts = 3;

    const std::string expected = R"(group_name: arm
start_state:
  joint_state:
    name: [j1]
    position: [0.25]
goal_constraints:
  - name: g
    joint_constraints:
      - joint_name: j1
        position: 0.5
        tolerance_above: 0.01
        tolerance_below: 0.0
        weight: 1.0
    position_constraints:
      - header: {frame_id: base}
        link_name: tool
        target_point_offset: {x: 0.0, y: 0.0, z: 0.0}
        constraint_region:
          primitives:
            - type: sphere
              dimensions: [0.01]
          primitive_poses:
            - position: {x: 0.0, y: 0.0, z: 0.0}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: ""}
        link_name: tool
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        absolute_x_axis_tolerance: 0.0
        absolute_y_axis_tolerance: 0.0
        absolute_z_axis_tolerance: 0.1
        weight: 1.0
allowed_planning_time: 2.5
planner_id: MGS
num_planning_attempts: 3
)";
    CHECK(motionPlanRequestToYaml(request) == expected);
    CHECK(parseMotionPlanRequest(expected, "tiny.yaml") == request);
}
