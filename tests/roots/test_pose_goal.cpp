// PoseGoal: satisfaction and distance from FK, deterministic valid samples, MoveIt constraints, RRTConnect.

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/scene/PoseGoal.h>

#include <catch2/catch.hpp>

#include "PandaWallProblem.h"

using namespace ompl_mgs;

namespace
{
    /// The hand pose of the goal configuration of the free-space problem, as a region.
    PoseGoalRegion handRegion(const roots_test::PandaProblem& p, bool withOrientation)
    {
        std::vector<double> q(p.model->variableCount());
        p.checker->mapping().toFull(*p.si->getStateSpace(), p.goal->get(), q.data());
        std::vector<Eigen::Isometry3d> poses(p.model->linkCount());
        p.model->forwardKinematics(q.data(), poses.data());
        const Eigen::Isometry3d hand = poses[static_cast<std::size_t>(p.model->linkIndex("panda_hand"))];
        PoseGoalRegion region;
        region.link = "panda_hand";
        region.regionPose = Eigen::Isometry3d::Identity();
        region.regionPose.translation() = hand.translation();
        region.radius = 0.01;
        region.orientationConstrained = withOrientation;
        region.orientation = Eigen::Quaterniond(hand.linear());
        region.orientationTolerance = Eigen::Vector3d::Constant(0.05);
        return region;
    }
}  // namespace

TEST_CASE("PoseGoal: satisfied exactly at the target, distance grows away from it", "[roots][posegoal]")
{
    const auto p = roots_test::pandaWallProblem(false);
    PoseGoal goal(p.si, p.model, p.group, p.checker->mapping(), handRegion(p, true), p.start->get());
    CHECK(goal.isSatisfied(p.goal->get()));
    CHECK(goal.distanceGoal(p.goal->get()) == 0.0);
    double d = -1.0;
    CHECK(!goal.isSatisfied(p.start->get(), &d));
    CHECK(d > 0.5);  // the hands are about 0.8 m apart
    // Joint 7 turns the hand about its own axis only: position stays, orientation leaves its 0.05 tolerance.
    ompl::base::ScopedState<> turned = *p.goal;
    turned[6] = turned[6] + 0.2;
    CHECK(goal.distanceGoal(turned.get()) == Approx(0.15).margin(1e-6));
    CHECK(!goal.isSatisfied(turned.get()));
    PoseGoal positionOnly(p.si, p.model, p.group, p.checker->mapping(), handRegion(p, false), p.start->get());
    CHECK(positionOnly.isSatisfied(turned.get()));
}

TEST_CASE("PoseGoal: samples are valid, satisfy the goal, and are deterministic", "[roots][posegoal]")
{
    const auto p = roots_test::pandaWallProblem(false);
    PoseGoalOptions options;
    options.maxSamples = 4;
    PoseGoal a(p.si, p.model, p.group, p.checker->mapping(), handRegion(p, true), p.start->get(), options);
    PoseGoal b(p.si, p.model, p.group, p.checker->mapping(), handRegion(p, true), p.start->get(), options);
    REQUIRE(a.maxSampleCount() == 4);
    REQUIRE(a.canSample());
    ompl::base::ScopedState<> sa(p.si->getStateSpace()), sb(p.si->getStateSpace());
    for (int i = 0; i < 6; ++i)
    {
        a.sampleGoal(sa.get());
        b.sampleGoal(sb.get());
        CHECK(p.si->isValid(sa.get()));
        CHECK(a.isSatisfied(sa.get()));
        CHECK(sa.reals() == sb.reals());
    }
    CHECK(a.samplesFound() >= 1);
    CHECK(a.samplesFound() <= 4);

    SECTION("an unreachable pose cannot be sampled")
    {
        PoseGoalRegion far = handRegion(p, false);
        far.regionPose.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);
        PoseGoalOptions few;
        few.maxAttempts = 5;
        PoseGoal unreachable(p.si, p.model, p.group, p.checker->mapping(), far, p.start->get(), few);
        CHECK(unreachable.maxSampleCount() == 0);
        CHECK(!unreachable.canSample());
    }
}

TEST_CASE("PoseGoal regions from MoveIt constraints", "[roots][posegoal]")
{
    const auto p = roots_test::pandaWallProblem(false);
    const std::vector<double> q = p.model->defaultPositions();
    GoalConstraints goal;
    PositionConstraint pc;
    pc.linkName = "panda_hand";
    pc.targetPointOffset = Eigen::Vector3d(0, 0, 0.1);
    SolidPrimitive box;
    box.type = SolidPrimitive::Type::Box;
    box.dimensions = {0.02, 0.04, 0.06};
    pc.regionPrimitives.push_back(box);
    Pose pose;
    pose.position = Eigen::Vector3d(0.4, 0.1, 0.5);
    pc.regionPoses.push_back(pose);
    goal.positionConstraints.push_back(pc);
    OrientationConstraint oc;
    oc.linkName = "panda_hand";
    oc.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    oc.absoluteXAxisTolerance = 0.1;
    oc.absoluteYAxisTolerance = 0.2;
    oc.absoluteZAxisTolerance = 0.3;
    goal.orientationConstraints.push_back(oc);

    const PoseGoalRegion region =
        PoseGoal::regionFromConstraints(goal, *p.model, q, "req.yaml: goal_constraints[0]");
    CHECK(region.link == "panda_hand");
    CHECK(region.shape == PoseGoalRegion::Shape::Box);
    CHECK(region.halfExtents.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
    CHECK(region.regionPose.translation().isApprox(Eigen::Vector3d(0.4, 0.1, 0.5)));
    CHECK(region.pointInLink == Eigen::Vector3d(0, 0, 0.1));
    CHECK(region.orientationConstrained);
    CHECK(region.orientationTolerance == Eigen::Vector3d(0.1, 0.2, 0.3));

    GoalConstraints cylinder = goal;
    cylinder.positionConstraints[0].regionPrimitives[0].type = SolidPrimitive::Type::Cylinder;
    try
    {
        PoseGoal::regionFromConstraints(cylinder, *p.model, q, "req.yaml: goal_constraints[0]");
        FAIL("expected InputError");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() ==
              "req.yaml: goal_constraints[0].position_constraints[0].constraint_region.primitives[0].type");
    }
    GoalConstraints otherLink = goal;
    otherLink.orientationConstraints[0].linkName = "panda_link7";
    CHECK_THROWS_AS(PoseGoal::regionFromConstraints(otherLink, *p.model, q, "g"), InputError);
    GoalConstraints badFrame = goal;
    badFrame.positionConstraints[0].frameId = "nowhere";
    CHECK_THROWS_AS(PoseGoal::regionFromConstraints(badFrame, *p.model, q, "g"), InputError);
}

TEST_CASE("RRTConnect solves a Panda pose goal in free space through PoseGoal", "[roots][posegoal]")
{
    const auto p = roots_test::pandaWallProblem(false);
    auto goal = std::make_shared<PoseGoal>(p.si, p.model, p.group, p.checker->mapping(), handRegion(p, true),
                                           p.start->get());
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(p.si);
    pdef->addStartState(*p.start);
    pdef->setGoal(goal);
    ompl::geometric::RRTConnect planner(p.si);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const ompl::base::PlannerStatus status =
        planner.solve(ompl::base::timedPlannerTerminationCondition(10.0));
    REQUIRE(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    CHECK(goal->isSatisfied(path->getStates().back()));
    CHECK(path->check());

    SECTION("the workspace selector takes the pose goal's target position")
    {
        WorkspaceRootSelector selector(p.model, p.group, p.checker->mapping(), workspaceObstacles(*p.world));
        RootRequest request{p.si, p.start->get(), {}, goal.get(), 9};
        const auto roots = selector.selectRoots(request);
        CHECK(selector.goalPosition() == goal->targetPosition());
        CHECK(selector.lastStats().goalRoots == 0);
        for (const auto& r : roots)
            CHECK(p.si->isValid(r.get()));
        // In free space the only attractor is the goal cell itself, kept as a root for a pose goal.
        CHECK(selector.lastStats().attractorsFound == 1);
    }
}
