// Scenario queries on the shipped robots: the IK, the tucked-arm envelope the mobile scenes are sized for,
// every generated start and goal valid under the FCL checker once read back from the written files, the pose
// goals matching the joint goals, bit-for-bit regeneration and the committed folders matching it.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/scenarios/ScenarioInverseKinematics.h>
#include <ompl_mgs/scenarios/ScenarioMobile.h>
#include <ompl_mgs/scenarios/ScenarioQueries.h>
#include <ompl_mgs/scenarios/ScenarioSceneBuilder.h>
#include <ompl_mgs/scenarios/ScenarioWriter.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace ompl_mgs;
namespace fs = std::filesystem;

namespace
{
    std::shared_ptr<const RobotModel> robotFor(ScenarioRobot robot)
    {
        return loadScenarioRobot(scenarioRobotInfo(robot), OMPL_MGS_SOURCE_DIR);
    }

    std::shared_ptr<const RobotModel> robotForScenario(const std::string& name)
    {
        return robotFor(makeScenarioEnvironment(name, 1, 1).robot);
    }

    std::string readText(const fs::path& path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    struct TempDir
    {
        fs::path path;
        explicit TempDir(const std::string& tag)
        {
            std::string pattern = (fs::temp_directory_path() / ("ompl_mgs_" + tag + "_XXXXXX")).string();
            REQUIRE(mkdtemp(pattern.data()) != nullptr);
            path = pattern;
        }
        ~TempDir() { fs::remove_all(path); }
    };

    std::map<std::string, std::string> folderContents(const fs::path& folder)
    {
        std::map<std::string, std::string> files;
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder))
            if (e.is_regular_file())
                files[fs::relative(e.path(), folder).string()] = readText(e.path());
        return files;
    }

    /// Full positions of a context's joint goal.
    std::vector<double> goalPositions(const ProblemContext& context)
    {
        REQUIRE(context.jointGoals.size() == 1);
        return context.fullPositions(context.jointGoals[0].get());
    }
}  // namespace

TEST_CASE("Scenario IK reaches the pose of a known Panda configuration")
{
    const auto model = robotFor(ScenarioRobot::Panda);
    const PlanningGroup& group = model->group("panda_arm");
    const ScenarioInverseKinematics ik(model, group, "panda_hand");
    std::vector<double> known = model->defaultPositions();
    const std::vector<double> values{0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5};
    for (std::size_t j = 0; j < values.size(); ++j)
        known[static_cast<std::size_t>(group.variables[j])] = values[j];
    const Eigen::Isometry3d target = ik.linkPose(known);
    std::vector<double> q = model->defaultPositions();
    const std::vector<double> ready{0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
    for (std::size_t j = 0; j < ready.size(); ++j)
        q[static_cast<std::size_t>(group.variables[j])] = ready[j];
    REQUIRE(ik.solve(target, q));
    const Eigen::Isometry3d reached = ik.linkPose(q);
    CHECK((reached.translation() - target.translation()).norm() < 2e-4);
    CHECK(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle() < 2e-3);
    // An unreachable target (3 m away) does not converge.
    Eigen::Isometry3d far = target;
    far.translation() = Eigen::Vector3d(3.0, 0.0, 0.5);
    CHECK_FALSE(ik.solve(far, q));
    CHECK_THROWS_AS(ScenarioInverseKinematics(model, group, "no_such_link"), InputError);
}

TEST_CASE("The tucked mobile manipulator fits the envelope the mobile scenes are sized for")
{
    const auto model = robotFor(ScenarioRobot::RidgebackUr10e);
    const ScenarioRobotInfo info = scenarioRobotInfo(ScenarioRobot::RidgebackUr10e);
    std::vector<double> tucked = model->defaultPositions();
    for (const auto& [name, value] : info.tuckedPositions)
        tucked[static_cast<std::size_t>(model->variableIndex(name))] = value;

    auto validIn = [&](const PlanningScene& scene)
    {
        MotionPlanRequest request;
        request.groupName = "base";
        request.startState.names = model->variableNames();
        request.startState.positions = tucked;
        const auto context = ProblemContext::build(model, scene, "envelope.yaml", request,
                                                   "envelope_request.yaml", "", PackageResolver());
        return context->checker->isValidFull(tucked.data());
    };
    using E = MobileRobotEnvelope;
    ScenarioSceneBuilder ceiling("ceiling", info.planningFrame);
    ceiling.addAlignedBox("ceiling", {-3, -3, E::TUCKED_HEIGHT}, {3, 3, E::TUCKED_HEIGHT + 0.1});
    CHECK(validIn(ceiling.scene()));
    ScenarioSceneBuilder low("low", info.planningFrame);
    low.addAlignedBox("ceiling", {-3, -3, E::TUCKED_HEIGHT - 0.2}, {3, 3, E::TUCKED_HEIGHT});
    CHECK_FALSE(validIn(low.scene()));  // the envelope is tight: 0.2 m lower and the arm hits
    // Walls 5 cm outside the footprint on all four sides: the folded arm does not stick out.
    ScenarioSceneBuilder box("box", info.planningFrame);
    const double x = E::HALF_LENGTH + 0.05, y = E::HALF_WIDTH + 0.05;
    box.addAlignedBox("walls", {x, -1, 0}, {x + 0.1, 1, 2});
    box.addAlignedBox("walls", {-x - 0.1, -1, 0}, {-x, 1, 2});
    box.addAlignedBox("walls", {-1, y, 0}, {1, y + 0.1, 2});
    box.addAlignedBox("walls", {-1, -y - 0.1, 0}, {1, -y, 2});
    CHECK(validIn(box.scene()));
}

TEST_CASE("Generated problems: valid starts and goals read back from the files, pose goals match")
{
    constexpr std::uint32_t COUNT = 3;
    TempDir dir("scenario_queries");
    for (const std::string& name : scenarioNames())
    {
        INFO(name);
        const auto model = robotForScenario(name);
        const ScenarioQueryGenerator generator(name, model);
        const std::vector<ScenarioProblem> problems =
            writeScenarioFolders(generator, 1, COUNT, dir.path.string());
        REQUIRE(problems.size() == COUNT);
        const fs::path jointFolder = scenarioJointFolder(dir.path.string(), name);
        const fs::path poseFolder = scenarioPoseFolder(dir.path.string(), name);
        const bool hasPose = name != "nav_xytheta";
        CHECK(folderContents(jointFolder).size() == 2 * COUNT);
        CHECK(fs::exists(poseFolder) == hasPose);
        if (hasPose)
            CHECK(folderContents(poseFolder).size() == 2 * COUNT);

        for (std::uint32_t i = 1; i <= COUNT; ++i)
        {
            const ScenarioProblem& p = problems[i - 1];
            const std::string number = scenarioFileNumber(i);
            const std::string sceneFile = (jointFolder / ("scene" + number + ".yaml")).string();
            const std::string requestFile = (jointFolder / ("request" + number + ".yaml")).string();
            REQUIRE(readPlanningScene(sceneFile) == p.scene);
            REQUIRE(readMotionPlanRequest(requestFile) == p.jointRequest);

            ProblemFiles files;
            files.urdf = std::string(OMPL_MGS_SOURCE_DIR) + "/" + generator.robotInfo().urdf;
            files.srdf = std::string(OMPL_MGS_SOURCE_DIR) + "/" + generator.robotInfo().srdf;
            for (const auto& [name, folder] : generator.robotInfo().packages)
                files.packages.emplace_back(name, std::string(OMPL_MGS_SOURCE_DIR) + "/" + folder);
            files.scene = sceneFile;
            files.request = requestFile;
            const auto context = ProblemContext::load(files);
            CHECK(context->startPositions == p.start);
            CHECK(context->checker->isValid(context->start.get()));
            // The context builds the goal from the constraint interval, so compare to rounding.
            const std::vector<double> goal = goalPositions(*context);
            REQUIRE(goal.size() == p.goal.size());
            for (std::size_t v = 0; v < goal.size(); ++v)
                CHECK(goal[v] == Approx(p.goal[v]).margin(1e-9));
            CHECK(context->checker->isValid(context->jointGoals[0].get()));
            CHECK(context->jointGoals[0] != context->start);

            if (hasPose)
            {
                const std::string poseRequestFile = (poseFolder / ("request" + number + ".yaml")).string();
                const MotionPlanRequest poseRequest = readMotionPlanRequest(poseRequestFile);
                REQUIRE(poseRequest == p.poseRequest);
                REQUIRE(poseRequest.goals.size() == 1);
                REQUIRE(poseRequest.goals[0].isPoseGoal());
                CHECK(poseRequest.startState == p.jointRequest.startState);
                CHECK(readText(poseFolder / ("scene" + number + ".yaml")) ==
                      readText(jointFolder / ("scene" + number + ".yaml")));
                // The goal configuration satisfies the pose goal.
                const PositionConstraint& pc = poseRequest.goals[0].positionConstraints[0];
                const OrientationConstraint& oc = poseRequest.goals[0].orientationConstraints[0];
                const ScenarioInverseKinematics fk(model, context->group, pc.linkName);
                const Eigen::Isometry3d reached = fk.linkPose(goal);
                CHECK((reached.translation() - pc.regionPoses[0].position).norm() <
                      pc.regionPrimitives[0].dimensions[0]);
                CHECK(Eigen::AngleAxisd(reached.linear() * oc.orientation.toRotationMatrix().transpose())
                          .angle() < oc.absoluteXAxisTolerance);
                // Start and goal are apart.
                const double separation = (fk.linkPose(p.start).translation() - reached.translation()).norm();
                CHECK(separation >= makeScenarioEnvironment(name, 1, 1).minimumSeparation);
            }
        }
    }
}

TEST_CASE("Regeneration is bit for bit, and the committed folders are that generation")
{
    constexpr std::uint32_t COUNT = 2;
    TempDir first("scenario_first"), second("scenario_second");
    for (const std::string& name : {std::string("panda_cage"), std::string("mm_warehouse")})
    {
        const ScenarioQueryGenerator generator(name, robotForScenario(name));
        writeScenarioFolders(generator, 1, COUNT, first.path.string());
        writeScenarioFolders(generator, 1, COUNT, second.path.string());
        // A stale file of a larger earlier run is removed; a foreign file is kept.
        std::ofstream(fs::path(scenarioJointFolder(second.path.string(), name)) / "scene0099.yaml") << "x";
        std::ofstream(fs::path(scenarioJointFolder(second.path.string(), name)) / "notes.txt") << "kept";
        writeScenarioFolders(generator, 1, COUNT, second.path.string());
        CHECK(fs::exists(fs::path(scenarioJointFolder(second.path.string(), name)) / "notes.txt"));
        fs::remove(fs::path(scenarioJointFolder(second.path.string(), name)) / "notes.txt");
    }
    writeGridFolder(1, GridSetSettings(), first.path.string());
    writeGridFolder(1, GridSetSettings(), second.path.string());
    const auto a = folderContents(first.path);
    CHECK(a.size() == 2 * 2 * COUNT * 2 + 10);
    CHECK(a == folderContents(second.path));

    // The committed problem sets were made with seed 1: their first files are exactly a fresh generation.
    const fs::path committed = fs::path(OMPL_MGS_SOURCE_DIR) / "benchmark_configs" / "scenarios";
    REQUIRE(fs::is_directory(committed));
    for (const auto& [file, text] : a)
    {
        INFO(file);
        CHECK(readText(committed / file) == text);
    }
}
