// The checker on the shipped Panda (robots/panda): contacts placed from forward kinematics, loading through
// ProblemContext::load from files, and the primitive and meshed models agreeing on a shelf scene.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "support/ScratchFolder.h"

using namespace ompl_mgs;

namespace
{
    const std::string pandaDir = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda";
    const std::vector<double> ready{0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};

    MotionPlanRequest readyRequest()
    {
        MotionPlanRequest request;
        request.groupName = "panda_arm";
        for (int i = 0; i < 7; ++i)
            request.startState.names.push_back("panda_joint" + std::to_string(i + 1));
        request.startState.positions = ready;
        return request;
    }

    std::shared_ptr<const RobotModel> panda(const std::string& urdf)
    {
        PackageResolver packages;
        packages.addPackage("panda", pandaDir);
        return RobotModel::load(pandaDir + "/" + urdf, pandaDir + "/panda.srdf", packages);
    }
}  // namespace

TEST_CASE("Panda: a box 1 mm beside the hand is clear, 1 mm into it collides", "[scene][panda]")
{
    const auto robot = panda("panda.urdf");
    const int hand = robot->linkIndex("panda_hand");
    REQUIRE(hand >= 0);
    const auto& shapes = robot->collisionGeometry(static_cast<std::size_t>(hand));
    REQUIRE(shapes.size() == 1);  // box 0.04 x 0.2 x 0.064 at z = 0.036 (robots/panda/panda.urdf)

    std::vector<double> q = robot->defaultPositions();
    for (int i = 0; i < 7; ++i)
        q[static_cast<std::size_t>(robot->variableIndex("panda_joint" + std::to_string(i + 1)))] = ready[i];
    std::vector<Eigen::Isometry3d> poses(robot->linkCount());
    robot->forwardKinematics(q.data(), poses.data());
    const Eigen::Isometry3d handBox = poses[static_cast<std::size_t>(hand)] * shapes[0].origin;

    for (const double gap : {0.001, -0.001})
    {
        // A 5 cm cube against the +y face (y = 0.1) of the hand's box, aligned with it.
        const Eigen::Isometry3d cube = handBox * Eigen::Translation3d(0.0, 0.1 + 0.025 + gap, 0.0);
        PlanningScene scene;
        SceneObject probe;
        probe.id = "probe";
        probe.primitives.push_back({SolidPrimitive::Type::Box, {0.05, 0.05, 0.05}});
        Pose pose;
        pose.position = cube.translation();
        pose.orientation = Eigen::Quaterniond(cube.linear());
        probe.primitivePoses.push_back(pose);
        scene.objects.push_back(probe);
        PackageResolver packages;
        const auto ctx =
            ProblemContext::build(robot, scene, "scene", readyRequest(), "request", "", packages);
        if (gap > 0)
        {
            CHECK(ctx->checker->isValid(ctx->start.get()));
            CHECK(ctx->checker->clearance(ctx->start.get()) == Approx(gap).margin(1e-5));
        }
        else
        {
            CHECK(ctx->checker->explainInvalid(ctx->start.get()).value_or("") == "panda_hand <-> probe");
        }
    }
}

TEST_CASE("Panda: ProblemContext::load reads robot, scene and request files", "[scene][panda]")
{
    const std::string folder = ompl_mgs::test::scratchFolder("test_scene_panda");
    const std::string scenePath = folder + "/test_scene_panda_scene.yaml";
    const std::string requestPath = folder + "/test_scene_panda_request.yaml";
    PlanningScene scene =
        readPlanningScene(std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/micro/panda_shelf.yaml");
    writePlanningScene(scene, scenePath);
    MotionPlanRequest request = readyRequest();
    GoalConstraints goal;
    goal.jointConstraints.push_back({"panda_joint1", 0.5, 0.0, 0.0, 1.0});
    request.goals.push_back(goal);
    goal.jointConstraints[0].position = 1.0;
    request.goals.push_back(goal);
    writeMotionPlanRequest(request, requestPath);

    ProblemFiles files;
    files.urdf = pandaDir + "/panda.urdf";
    files.srdf = pandaDir + "/panda.srdf";
    files.packages.emplace_back("panda", pandaDir);
    files.scene = scenePath;
    files.request = requestPath;
    const auto ctx = ProblemContext::load(files);
    CHECK(ctx->space->getDimension() == 7);
    CHECK(ctx->world->bodyCount() == 7);
    CHECK(ctx->checker->isValid(ctx->start.get()));
    REQUIRE(ctx->jointGoals.size() == 2);
    CHECK(
        ctx->fullPositions(
            ctx->jointGoals[1].get())[static_cast<std::size_t>(ctx->robot->variableIndex("panda_joint1"))] ==
        1.0);
    const auto pdef = ctx->makeProblemDefinition();
    CHECK(pdef->getGoal()->isSatisfied(ctx->jointGoals[0].get()));
    CHECK(pdef->getGoal()->isSatisfied(ctx->jointGoals[1].get()));

    files.group = "hand";  // the fingers only: a different space, the arm held at the start
    CHECK_THROWS_AS(ProblemContext::load(files), InputError);  // the goals name arm joints
    std::remove(scenePath.c_str());
    std::remove(requestPath.c_str());
}

TEST_CASE("Panda: primitive and meshed models agree on most random states of the shelf", "[scene][panda]")
{
    const PlanningScene scene =
        readPlanningScene(std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/micro/panda_shelf.yaml");
    PackageResolver packages;
    packages.addPackage("panda", pandaDir);
    const auto primitive =
        ProblemContext::build(panda("panda.urdf"), scene, "shelf", readyRequest(), "request", "", packages);
    const auto meshed = ProblemContext::build(panda("panda_mesh.urdf"), scene, "shelf", readyRequest(),
                                              "request", "", packages);
    std::mt19937_64 generator(7);
    int agree = 0;
    int valid = 0;
    const int count = 500;
    for (int i = 0; i < count; ++i)
    {
        ompl::base::ScopedState<> a(primitive->space);
        ompl::base::ScopedState<> b(meshed->space);
        for (std::size_t k = 0; k < 7; ++k)
        {
            const auto v = static_cast<std::size_t>(primitive->group.variables[k]);
            std::uniform_real_distribution<double> uniform(primitive->robot->variableLower(v),
                                                           primitive->robot->variableUpper(v));
            a[k] = b[k] = uniform(generator);
        }
        const bool validPrimitive = primitive->checker->isValid(a.get());
        agree += validPrimitive == meshed->checker->isValid(b.get()) ? 1 : 0;
        valid += validPrimitive ? 1 : 0;
    }
    // The primitives cover the meshes closely (robots/panda); they differ only near contact.
    CHECK(agree >= count * 9 / 10);
    CHECK(valid > count / 5);
    CHECK(valid < count * 19 / 20);
}
