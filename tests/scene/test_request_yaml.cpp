// MoveIt motion plan request YAML: joint and pose goals, MotionBenchMaker layout, round trips, errors.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/RequestYaml.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

using namespace ompl_mgs;

namespace
{
    std::string requestError(const std::string& text)
    {
        try
        {
            parseMotionPlanRequest(text, "request0001.yaml");
        }
        catch (const InputError& e)
        {
            return e.what();
        }
        return "";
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

    const std::string text = motionPlanRequestToYaml(request);
    const MotionPlanRequest back = parseMotionPlanRequest(text, "written.yaml");
    CHECK(back == request);
    CHECK(motionPlanRequestToYaml(back) == text);
    REQUIRE(back.goals.size() == 2);
    CHECK(back.goals[1].isPoseGoal());

    // Through a file as well.
    const std::string path = std::string(OMPL_MGS_BINARY_DIR) + "/test_scene_request_roundtrip.yaml";
    writeMotionPlanRequest(request, path);
    CHECK(readMotionPlanRequest(path) == request);
    std::remove(path.c_str());

    MotionPlanRequest changed = back;
    changed.goals[1].orientationConstraints[0].absoluteZAxisTolerance = 3.0;
    CHECK(changed != request);
}

TEST_CASE("Request errors name the file, the field and the problem", "[scene][yaml][errors]")
{
    CHECK(requestError(jointRequest) == "");

    std::string text = jointRequest;
    text.replace(text.find("position: 0.5"), 13, "position: .nan");
    CHECK(requestError(text) ==
          "request0001.yaml: goal_constraints[0].joint_constraints[0].position: expected a "
          "finite number, got '.nan'");

    text = jointRequest;
    text.replace(text.find("position: [0.1, 0.2]"), 20, "position: [0.1]");
    CHECK(requestError(text) ==
          "request0001.yaml: start_state.joint_state: name has 2 entries but position has 1");

    text = jointRequest;
    text.replace(text.find("- {joint_name: panda_joint2, "), 29, "- {");
    CHECK(requestError(text) ==
          "request0001.yaml: goal_constraints[0].joint_constraints[1].joint_name: missing field");

    text = jointRequest;
    text.replace(text.find("tolerance_above: 0.001"), 22, "tolerance_above: -1");
    CHECK(requestError(text) ==
          "request0001.yaml: goal_constraints[0].joint_constraints[0].tolerance_above: must not be negative");

    text = jointRequest;
    text.replace(text.find("num_planning_attempts: 2"), 24, "num_planning_attempts: two");
    CHECK(requestError(text) ==
          "request0001.yaml: num_planning_attempts: expected a whole number, got 'two'");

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
    CHECK(requestError("a: [1, 2\n").rfind("request0001.yaml: malformed YAML", 0) == 0);
    CHECK_THROWS_AS(readMotionPlanRequest("/nonexistent/request.yaml"), InputError);
}
