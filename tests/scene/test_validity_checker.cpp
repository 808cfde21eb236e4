// The FCL validity checker and the problem context on the hand-made tiny arm (TinyArm.h), where contacts,
// distances and limits are known exactly.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <thread>

#include "scene/TinyArm.h"
#include "support/InputErrorOf.h"
#include "support/SceneTestSupport.h"
#include "support/ScratchFolder.h"

using namespace ompl_mgs;
using namespace ompl_mgs::test;  // support/: scene objects, InputError helpers
using namespace ompl_mgs_test;   // the tiny arm

TEST_CASE("A box 1 mm beyond a link is clear, 1 mm into it collides", "[scene][checker]")
{
    const std::vector<double> q{0.3, -0.5, 0.7};
    const auto robot = tinyArm();
    const Eigen::Isometry3d tip = link3Tip(*robot, q);
    for (const double gap : {0.001, -0.001})
    {
        // A 0.1 m cube aligned with link3, its near face gap beyond link3's far face.
        PlanningScene scene;
        scene.objects.push_back(
            boxObject("probe", Eigen::Vector3d(0.1, 0.1, 0.1), tip * Eigen::Translation3d(0.05 + gap, 0, 0)));
        const auto ctx = tinyArmContext(scene, armRequest("arm", q));
        REQUIRE(ctx->checker->world().bodyCount() == 1);
        const bool valid = ctx->checker->isValid(ctx->start.get());
        const auto reason = ctx->checker->explainInvalid(ctx->start.get());
        if (gap > 0)
        {
            CHECK(valid);
            CHECK_FALSE(reason);
            CHECK(ctx->checker->clearance(ctx->start.get()) == Approx(gap).margin(1e-6));
        }
        else
        {
            CHECK_FALSE(valid);
            REQUIRE(reason);
            CHECK(*reason == "link3 <-> probe");
            CHECK(ctx->checker->clearance(ctx->start.get()) <= 0.0);
        }
    }
}

TEST_CASE("Self-collision is found, and SRDF-disabled pairs are skipped", "[scene][checker]")
{
    const MotionPlanRequest folded = armRequest("arm", {0.0, 2.8, 2.8});
    const auto checked = tinyArmContext(PlanningScene(), folded);
    const auto& pairs = checked->robot->selfCollisionPairs();
    const int link1 = checked->robot->linkIndex("link1");
    const int link3 = checked->robot->linkIndex("link3");
    CHECK(std::find(pairs.begin(), pairs.end(), std::make_pair(link1, link3)) != pairs.end());
    CHECK_FALSE(checked->checker->isValid(checked->start.get()));
    CHECK(checked->checker->explainInvalid(checked->start.get()).value_or("") == "link1 <-> link3");

    const auto disabled = tinyArmContext(
        PlanningScene(), folded, 0.0, R"(<disable_collisions link1="link1" link2="link3" reason="test"/>)");
    const auto& fewer = disabled->robot->selfCollisionPairs();
    CHECK(std::find(fewer.begin(), fewer.end(), std::make_pair(link1, link3)) == fewer.end());
    CHECK(disabled->checker->isValid(disabled->start.get()));
    CHECK_FALSE(disabled->checker->explainInvalid(disabled->start.get()));

    // Unfolded, nothing touches.
    const auto straight = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}));
    CHECK(straight->checker->isValid(straight->start.get()));
}

TEST_CASE("Clearance equals the analytic robot-world distance", "[scene][checker]")
{
    // A sphere of radius 0.05 centred at (1.6, 0, 0.11).
    PlanningScene scene;
    SceneObject ball;
    ball.id = "ball";
    ball.primitives.push_back({SolidPrimitive::Type::Sphere, {0.05}});
    Pose at;
    at.position = Eigen::Vector3d(1.6, 0.0, 0.11);
    ball.primitivePoses.push_back(at);
    scene.objects.push_back(ball);

    // Straight along x: link3's far face x = 1.4 faces the sphere: 1.6 - 0.05 - 1.4.
    const auto along = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}));
    CHECK(along->checker->clearance(along->start.get()) == Approx(0.15).margin(1e-6));

    // Turned to +y: the nearest body is the base box's edge (0.1, y, 0.05).
    const auto turned = tinyArmContext(scene, armRequest("arm", {M_PI / 2, 0.0, 0.0}));
    const double expected = std::hypot(1.5, 0.06) - 0.05;
    CHECK(turned->checker->clearance(turned->start.get()) == Approx(expected).margin(1e-6));

    // No world: infinite clearance.
    const auto empty = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}));
    CHECK(std::isinf(empty->checker->clearance(empty->start.get())));
}

TEST_CASE("Joints outside the group stay at the request's start values", "[scene][checker]")
{
    // A post where link3's tip is when joint1 = pi/2 (arm along +y).
    PlanningScene scene;
    Eigen::Isometry3d postPose = Eigen::Isometry3d::Identity();
    postPose.translation() = Eigen::Vector3d(0.0, 1.42, 0.11);
    scene.objects.push_back(boxObject("post", Eigen::Vector3d(0.1, 0.1, 0.1), postPose));

    const auto turned = tinyArmContext(scene, armRequest("elbow", {M_PI / 2, 0.0, 0.0}));
    REQUIRE(turned->space->getDimension() == 2);
    const auto zero = groupState(*turned, {0.0, 0.0});
    CHECK(turned->fullPositions(zero.get()) == std::vector<double>{M_PI / 2, 0.0, 0.0});
    CHECK(turned->checker->explainInvalid(zero.get()).value_or("") == "link3 <-> post");
    // Bending the elbow moves the tip off the post.
    CHECK(turned->checker->isValid(groupState(*turned, {0.5, 0.0}).get()));

    const auto straight = tinyArmContext(scene, armRequest("elbow", {0.0, 0.0, 0.0}));
    CHECK(straight->checker->isValid(groupState(*straight, {0.0, 0.0}).get()));
    CHECK(straight->fullPositions(zero.get())[0] == 0.0);
}

TEST_CASE("A collision of links the group cannot move makes every state invalid", "[scene][checker]")
{
    // link1 is held by joint1 (outside group "elbow"); a block across it is decided once, for all states.
    PlanningScene scene;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.25, 0.0, 0.11);
    scene.objects.push_back(boxObject("block", Eigen::Vector3d(0.05, 0.3, 0.05), pose));
    const auto ctx = tinyArmContext(scene, armRequest("elbow", {0.0, 0.0, 0.0}));
    for (const double q2 : {-2.0, 0.0, 1.0})
        CHECK(ctx->checker->explainInvalid(groupState(*ctx, {q2, 0.5}).get()).value_or("") ==
              "link1 <-> block");
    CHECK(ctx->checker->explainInvalid(groupState(*ctx, {3.0, 0.5}).get()).value_or("") ==
          "joint joint2 out of limits");
    // Turning joint1 (start) away clears it.
    const auto away = tinyArmContext(scene, armRequest("elbow", {M_PI / 2, 0.0, 0.0}));
    CHECK(away->checker->isValid(groupState(*away, {0.0, 0.5}).get()));
    // Planned with joint1 in the group, link1 moves and the block only blocks some states.
    const auto full = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}));
    CHECK_FALSE(full->checker->isValid(groupState(*full, {0.0, 0.0, 0.5}).get()));
    CHECK(full->checker->isValid(groupState(*full, {M_PI / 2, 0.0, 0.5}).get()));
}

TEST_CASE("A state beyond a joint limit names the joint", "[scene][checker]")
{
    const auto ctx = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}));
    const auto beyond = groupState(*ctx, {0.0, 2.9000001, 0.0});
    CHECK_FALSE(ctx->checker->isValid(beyond.get()));
    CHECK(ctx->checker->explainInvalid(beyond.get()).value_or("") == "joint joint2 out of limits");
    const auto atLimit = groupState(*ctx, {-3.1, 2.9, -2.9});
    CHECK(ctx->checker->isValid(atLimit.get()));
    CHECK(ctx->checker->checkCount() == 2);
    CHECK(ctx->checker->invalidCount() == 1);
    ctx->checker->resetCounters();
    CHECK(ctx->checker->checkCount() == 0);
}

TEST_CASE("Meshes: inline triangles and an STL file relative to the scene file collide", "[scene][checker]")
{
    const std::vector<double> q{0.0, 0.0, 0.0};
    const std::string folder = ompl_mgs::test::scratchFolder("test_scene_meshes");
    std::filesystem::create_directories(folder + "/meshes");
    // A unit cube centred at the origin, as an ASCII STL.
    ompl_mgs::test::writeCubeStl(folder + "/meshes/cube.stl", 0.5);
    // The cube scaled to 0.1 m, centred 0.04 m beyond the tip (overlaps by 1 cm), or scaled to 0.06 m
    // (clear by 1 cm).
    for (const double size : {0.1, 0.06})
    {
        PlanningScene scene;
        SceneObject object;
        object.id = "crate";
        MeshShape mesh;
        mesh.resource = "meshes/cube.stl";
        mesh.scale = Eigen::Vector3d::Constant(size);
        object.meshes.push_back(mesh);
        Pose at;
        at.position = Eigen::Vector3d(1.44, 0.0, 0.11);
        object.meshPoses.push_back(at);
        scene.objects.push_back(object);
        const auto ctx = ProblemContext::build(tinyArm(), scene, folder + "/scene.yaml", armRequest("arm", q),
                                               "request.yaml", "", PackageResolver());
        REQUIRE(ctx->world->bodyCount() == 1);
        CHECK(ctx->world->body(0).description == "mesh meshes/cube.stl");
        if (size > 0.08)
        {
            CHECK(ctx->checker->explainInvalid(ctx->start.get()).value_or("") == "link3 <-> crate");
        }
        else
        {
            CHECK(ctx->checker->isValid(ctx->start.get()));
            CHECK(ctx->checker->clearance(ctx->start.get()) == Approx(0.01).margin(1e-6));
        }
    }

    // A single inline triangle standing across link3 (x = 1.2), then moved beyond the tip.
    for (const double x : {1.2, 1.5})
    {
        PlanningScene scene;
        SceneObject object;
        object.id = "sheet";
        MeshShape sheet;
        sheet.vertices = {{x, -0.5, 0.0}, {x, 0.5, 0.0}, {x, 0.0, 0.5}};
        sheet.triangles = {{0, 1, 2}};
        object.meshes.push_back(sheet);
        object.meshPoses.push_back(Pose());
        scene.objects.push_back(object);
        const auto ctx = tinyArmContext(scene, armRequest("arm", q));
        CHECK(ctx->checker->isValid(ctx->start.get()) == (x > 1.4));
    }
}

TEST_CASE("Objects in a link frame or a fixed frame are placed through it", "[scene][checker]")
{
    // The same post as above, given in link1's frame (start joint1 = pi/2) and through a fixed frame.
    PlanningScene inLink;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = Eigen::Vector3d(1.42, 0.0, 0.0);
    inLink.objects.push_back(boxObject("post", Eigen::Vector3d(0.1, 0.1, 0.1), local));
    inLink.objects[0].frameId = "link1";
    const auto a = tinyArmContext(inLink, armRequest("elbow", {M_PI / 2, 0.0, 0.0}));
    CHECK(a->checker->explainInvalid(groupState(*a, {0.0, 0.0}).get()).value_or("") == "link3 <-> post");

    PlanningScene inFixed = inLink;
    inFixed.objects[0].frameId = "marker";
    FixedFrame marker;
    marker.parentFrame = "base_link";
    marker.childFrame = "marker";
    marker.transform.position = Eigen::Vector3d(0.0, 0.0, 0.11);
    marker.transform.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    inFixed.fixedFrames.push_back(marker);
    const auto b = tinyArmContext(inFixed, armRequest("elbow", {0.0, 0.0, 0.0}));
    CHECK(b->world->body(0).pose.translation().isApprox(Eigen::Vector3d(0.0, 1.42, 0.11), 1e-12));

    PlanningScene unknown = inLink;
    unknown.objects[0].frameId = "nowhere";
    CHECK(inputErrorOf(
              [&] {
                  tinyArmContext(unknown, armRequest("elbow", {0.0, 0.0, 0.0}));
              }) ==
          "scene.yaml: world.collision_objects[0].header.frame_id: unknown frame 'nowhere' (not a robot link "
          "nor "
          "a fixed frame)");
}

TEST_CASE("Concurrent checks from several threads give the single-thread answers", "[scene][checker]")
{
    PlanningScene scene;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.6, 0.6, 0.11);
    scene.objects.push_back(boxObject("block", Eigen::Vector3d(0.3, 0.3, 0.3), pose));
    const auto ctx = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}));

    std::vector<ompl::base::ScopedState<>> states;
    for (int i = 0; i < 400; ++i)
        states.push_back(
            groupState(*ctx, {-3.0 + 0.015 * i, 2.9 * std::sin(0.37 * i), 2.9 * std::cos(0.11 * i)}));
    std::vector<char> expected;
    for (const auto& s : states)
        expected.push_back(ctx->checker->isValid(s.get()) ? 1 : 0);
    const long validCount = std::count(expected.begin(), expected.end(), 1);
    CHECK(validCount > 50);  // a mix of valid and invalid states
    CHECK(validCount < 350);

    ctx->checker->resetCounters();
    std::vector<std::vector<char>> answers(4, std::vector<char>(states.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < answers.size(); ++t)
        threads.emplace_back(
            [&, t]
            {
                for (int round = 0; round < 5; ++round)
                    for (std::size_t i = 0; i < states.size(); ++i)
                        answers[t][i] =
                            ctx->checker->isValid(states[(i + 97 * t) % states.size()].get()) ? 1 : 0;
            });
    for (auto& thread : threads)
        thread.join();
    for (std::size_t t = 0; t < answers.size(); ++t)
        for (std::size_t i = 0; i < states.size(); ++i)
            REQUIRE(answers[t][i] == expected[(i + 97 * t) % states.size()]);
    CHECK(ctx->checker->checkCount() == 4 * 5 * states.size());
}

TEST_CASE("The context sets a 1 degree motion resolution and builds joint goals", "[scene][context]")
{
    MotionPlanRequest request = armRequest("elbow", {0.25, 0.0, 0.0});
    GoalConstraints goal;
    goal.jointConstraints.push_back({"joint3", 1.5, 0.0, 0.0, 1.0});
    goal.jointConstraints.push_back({"joint1", 0.25, 0.0, 0.0, 1.0});  // outside the group, met by the start
    request.goals.push_back(goal);
    const auto ctx = tinyArmContext(PlanningScene(), request);
    CHECK(ctx->si->getStateValidityCheckingResolution() * ctx->space->getMaximumExtent() ==
          Approx(M_PI / 180).epsilon(1e-12));
    REQUIRE(ctx->jointGoals.size() == 1);
    CHECK(ctx->fullPositions(ctx->jointGoals[0].get()) == std::vector<double>{0.25, 0.0, 1.5});
    const auto pdef = ctx->makeProblemDefinition();
    CHECK(pdef->getStartStateCount() == 1);
    CHECK(pdef->getGoal()->isSatisfied(ctx->jointGoals[0].get()));
    CHECK_FALSE(pdef->getGoal()->isSatisfied(ctx->start.get()));

    // A straight motion through a thin wall is rejected at this resolution.
    PlanningScene wall;
    Eigen::Isometry3d wallPose = Eigen::Isometry3d::Identity();
    wallPose.translation() = Eigen::Vector3d(1.3, 0.0, 0.11);
    wall.objects.push_back(boxObject("wall", Eigen::Vector3d(0.1, 0.005, 0.5), wallPose));
    const auto walled = tinyArmContext(wall, armRequest("arm", {0.0, 0.0, 0.0}));
    const auto left = groupState(*walled, {-0.3, 0.0, 0.0});
    const auto right = groupState(*walled, {0.3, 0.0, 0.0});
    CHECK(walled->si->isValid(left.get()));
    CHECK(walled->si->isValid(right.get()));
    CHECK_FALSE(walled->si->checkMotion(left.get(), right.get()));
}

TEST_CASE("Bad input to the context is an InputError naming file and field", "[scene][context][errors]")
{
    const PlanningScene none;
    CHECK(inputErrorOf(
              [&] {
                  tinyArmContext(none, armRequest("legs", {0, 0, 0}));
              }) == "request.yaml: group_name: unknown group 'legs' (groups: arm, elbow)");
    CHECK(inputErrorOf(
              [&] {
                  tinyArmContext(none, armRequest("", {0, 0, 0}));
              }) == "request.yaml: group_name: no planning group (give --group or the request's group_name)");

    MotionPlanRequest unknownStart = armRequest("arm", {0, 0, 0});
    unknownStart.startState.names[1] = "joint9";
    CHECK(inputErrorOf([&] { tinyArmContext(none, unknownStart); }) ==
          "request.yaml: start_state.joint_state.name[1]: unknown joint 'joint9'");

    PlanningScene unknownSceneJoint;
    unknownSceneJoint.robotState.names = {"elbow_joint"};
    unknownSceneJoint.robotState.positions = {0.0};
    CHECK(inputErrorOf(
              [&] {
                  tinyArmContext(unknownSceneJoint, armRequest("arm", {0, 0, 0}));
              }) == "scene.yaml: robot_state.joint_state.name[0]: unknown joint 'elbow_joint'");

    MotionPlanRequest unknownGoal = armRequest("arm", {0, 0, 0});
    GoalConstraints goal;
    goal.jointConstraints.push_back({"joint7", 1.0, 0.0, 0.0, 1.0});
    unknownGoal.goals.push_back(goal);
    CHECK(inputErrorOf([&] { tinyArmContext(none, unknownGoal); }) ==
          "request.yaml: goal_constraints[0].joint_constraints[0].joint_name: unknown joint 'joint7'");

    MotionPlanRequest movesFixed = armRequest("elbow", {0, 0, 0});
    goal.jointConstraints[0].jointName = "joint1";
    movesFixed.goals.push_back(goal);
    CHECK(inputErrorOf([&] { tinyArmContext(none, movesFixed); }) ==
          "request.yaml: goal_constraints[0].joint_constraints[0].joint_name: joint 'joint1' is not in group "
          "'elbow' and the goal moves it");

    MotionPlanRequest poseGoal = armRequest("arm", {0, 0, 0});
    GoalConstraints pose;
    PositionConstraint position;
    position.linkName = "gripper";
    position.regionPrimitives = {{SolidPrimitive::Type::Sphere, {0.01}}};
    position.regionPoses = {Pose()};
    pose.positionConstraints.push_back(position);
    poseGoal.goals.push_back(pose);
    CHECK(inputErrorOf([&] { tinyArmContext(none, poseGoal); }) ==
          "request.yaml: goal_constraints[0].position_constraints[0].link_name: unknown link 'gripper'");
    poseGoal.goals[0].positionConstraints[0].linkName = "link3";
    const auto withPose = tinyArmContext(none, poseGoal);
    CHECK(withPose->poseGoalIndices == std::vector<std::size_t>{0});
    CHECK(inputErrorOf([&] { withPose->makeProblemDefinition(); }) ==
          "request.yaml: goal_constraints: pose goals need a pose goal factory");

    PlanningScene badMesh;
    SceneObject object;
    object.id = "ghost";
    MeshShape mesh;
    mesh.resource = "meshes/does_not_exist.stl";
    object.meshes.push_back(mesh);
    object.meshPoses.push_back(Pose());
    badMesh.objects.push_back(object);
    const std::string meshError = inputErrorOf(
        [&] {
            tinyArmContext(badMesh, armRequest("arm", {0, 0, 0}));
        });
    CHECK(meshError.rfind("scene.yaml: world.collision_objects[0].meshes[0]", 0) == 0);
    CHECK(meshError.find("does_not_exist.stl") != std::string::npos);

    ProblemFiles files;
    files.urdf = "/nonexistent/robot.urdf";
    CHECK(inputErrorOf([&] { ProblemContext::load(files); }).find("/nonexistent/robot.urdf") !=
          std::string::npos);
}

TEST_CASE("Cylinder and cone dimensions follow MoveIt's order (height, radius)", "[scene][checker]")
{
    // The arm lies along x at zero: link3 spans x in [1.0, 1.4], y in [-0.05, 0.05], z in [0.06, 0.16].
    const auto clearanceWith = [](SolidPrimitive primitive, const Eigen::Vector3d& centre)
    {
        PlanningScene scene;
        SceneObject object;
        object.id = "shape";
        object.primitives.push_back(std::move(primitive));
        Pose at;
        at.position = centre;
        object.primitivePoses.push_back(at);
        scene.objects.push_back(object);
        const auto ctx = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}));
        return ctx->checker->clearance(ctx->start.get());
    };
    // A vertical pole (height 1, radius 0.05) 0.2 m to the side of link3: 0.2 - 0.05 - 0.05.
    CHECK(clearanceWith({SolidPrimitive::Type::Cylinder, {1.0, 0.05}}, {1.2, 0.2, 0.11}) ==
          Approx(0.1).margin(1e-6));
    // A cone (height 0.4, radius 0.1) whose base is 1 cm above link3's top face.
    CHECK(clearanceWith({SolidPrimitive::Type::Cone, {0.4, 0.1}}, {1.2, 0.0, 0.16 + 0.01 + 0.2}) ==
          Approx(0.01).margin(1e-5));
}
