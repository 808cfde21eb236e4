// The plan view of real planner runs: the Panda on the tiny shelf query (MGS with workspace roots, WAStar),
// a failed run, a saved plan and its bad joint names, a scene without obstacles and a robot without
// collision geometry.

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/scene/PoseGoal.h>
#include <ompl_mgs/setup/RobotPlannerSetup.h>
#include <ompl_mgs/view/PlanView.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "scene/TinyArm.h"
#include "support/InputErrorOf.h"

using namespace ompl_mgs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string SOURCE = OMPL_MGS_SOURCE_DIR;

    std::shared_ptr<ProblemContext> shelfQuery(
        const std::string& scene = "/benchmark_configs/tiny/shelf/scene0001.yaml")
    {
        ProblemFiles files;
        files.urdf = SOURCE + "/robots/panda/panda.urdf";
        files.srdf = SOURCE + "/robots/panda/panda.srdf";
        files.scene = scene.empty() ? "" : SOURCE + scene;
        files.request = SOURCE + "/benchmark_configs/tiny/shelf/request0001.yaml";
        return ProblemContext::load(files);
    }

    struct Run
    {
        ob::PlannerPtr planner;
        ob::PlannerStatus status;
        std::shared_ptr<og::PathGeometric> path;
    };

    /// One run of a registry planner as mgs_plan makes it (robot set-up, prepared for the view).
    Run plan(const ProblemContext& context, const std::string& name,
             const std::vector<std::string>& params = {}, double seconds = 10.0)
    {
        Run run;
        run.planner = PlannerRegistry::withDefaults().create(name, context.si);
        run.planner->setProblemDefinition(context.makeProblemDefinition(makePoseGoalFactory()));
        configurePlannerForRobot(*run.planner, context);
        applyPlannerParams(*run.planner, params, "test");
        prepareForView(*run.planner);
        run.planner->setup();
        run.status = run.planner->solve(seconds);
        if (run.planner->getProblemDefinition()->hasSolution())
            run.path = std::make_shared<og::PathGeometric>(
                *run.planner->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>());
        return run;
    }

    PlanViewData viewOf(const ProblemContext& context, const Run& run)
    {
        return makePlanView(
            context, *run.planner,
            {run.status.asString(), run.status == ob::PlannerStatus::EXACT_SOLUTION, run.path.get()});
    }

    Eigen::Vector3d linkPosition(const ProblemContext& context, const std::vector<double>& full,
                                 const std::string& link)
    {
        std::vector<Eigen::Isometry3d> poses(context.robot->linkCount());
        context.robot->forwardKinematics(full.data(), poses.data());
        return poses[static_cast<std::size_t>(context.robot->linkIndex(link))].translation();
    }

    /// Position of link l in frame f of a poses array (links x 7 floats per frame).
    Eigen::Vector3d posed(const std::vector<float>& poses, std::size_t links, std::size_t frame,
                          std::size_t l)
    {
        const std::size_t at = 7 * (frame * links + l);
        return Eigen::Vector3d(poses[at], poses[at + 1], poses[at + 2]);
    }

    bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
    {
        return (a - b).norm() < 1e-5;
    }

    std::string tempFile(const std::string& name)
    {
        return (std::filesystem::temp_directory_path() / ("view_" + std::to_string(::getpid()) + "_" + name))
            .string();
    }
}  // namespace

TEST_CASE("MGS on the Panda shelf: scene, robot along the path and the search layers", "[view]")
{
    const auto context = shelfQuery();
    // Workspace roots, so that the view has attractors and a BFS field to show. FOCAL by the joint distance:
    // on this query the arm's default (bfs alone) sits on the goal cell's plateau for seconds (docs/mgs.md,
    // "Known weaknesses"), and what is tested here is the view, not the planner's speed.
    const Run run = plan(*context, "MGS", {"root_selection=workspace", "focal_heuristic=joint"});
    REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    const PlanViewData view = viewOf(*context, run);
    CHECK(view.solved);
    CHECK(view.planner == "MGS");
    CHECK(view.endEffector == context->group.tipLink);

    // Obstacles and robot shapes are the checker's, one shape record per FCL geometry.
    CHECK(view.obstacles.size() == context->world->bodyCount());
    REQUIRE(view.links.size() == context->robot->linkCount());
    for (std::size_t l = 0; l < view.links.size(); ++l)
        CHECK(view.links[l].shapes.size() == context->robot->collisionGeometry(l).size());

    // Start and path poses are the model's forward kinematics.
    const std::size_t links = view.links.size();
    const auto tip = static_cast<std::size_t>(context->robot->linkIndex(view.endEffector));
    CHECK(near(posed(view.startPoses, links, 0, tip),
               linkPosition(*context, context->startPositions, view.endEffector)));
    REQUIRE(view.waypointFrames.size() == run.path->getStateCount());
    CHECK(view.waypointFrames.front() == 0);
    CHECK(view.waypointFrames.back() + 1 == view.frameCount());
    CHECK(view.frameCount() > run.path->getStateCount());  // densified between the lattice's long steps
    for (std::size_t i = 0; i < run.path->getStateCount(); i += 17)
    {
        const auto full = context->fullPositions(run.path->getState(static_cast<unsigned int>(i)));
        CHECK(near(posed(view.pathPoses, links, view.waypointFrames[i], tip),
                   linkPosition(*context, full, view.endEffector)));
        const std::size_t f = view.waypointFrames[i];
        CHECK(near(Eigen::Vector3d(view.endEffectorPath[3 * f], view.endEffectorPath[3 * f + 1],
                                   view.endEffectorPath[3 * f + 2]),
                   linkPosition(*context, full, view.endEffector)));
    }
    CHECK(view.invalidFrames.empty());
    CHECK(view.goalPoses.size() == view.startPoses.size());

    // Search layers: every PlannerData vertex, tagged by sub-graph; expansions from MGS's own log.
    ob::PlannerData data(context->si);
    run.planner->getPlannerData(data);
    const SearchLayers& s = view.search;
    REQUIRE(s.stateCount() == data.numVertices());
    CHECK(s.colourBy == "subgraph");
    for (unsigned int i = 0; i < data.numVertices(); i += 97)
        CHECK(s.tags[i] == data.getVertex(i).getTag());
    const auto* mgs = dynamic_cast<const MGS*>(run.planner.get());
    REQUIRE(mgs->search() != nullptr);
    REQUIRE(s.expandedBy.size() == s.stateCount());
    std::size_t expanded = 0, logged = 0;
    for (std::size_t i = 0; i < s.stateCount(); ++i)
    {
        expanded += s.expanded[i];
        logged += s.expandedBy[i] != SearchLayers::NOT_EXPANDED_BY ? 1 : 0;
        if (s.expandedBy[i] != SearchLayers::NOT_EXPANDED_BY)
            CHECK(s.expanded[i] == 1);
    }
    CHECK(expanded > 10);
    CHECK(logged == expanded);
    CHECK(expanded <= mgs->search()->stats().expansions);
    REQUIRE(s.roots.size() == mgs->search()->subgraphCount());
    CHECK(s.roots[0].kind == "start");
    CHECK(near(s.roots[0].position, linkPosition(*context, context->startPositions, view.endEffector)));
    CHECK(s.merges == static_cast<std::int64_t>(mgs->search()->stats().merges));
    for (const SubGraphRootView& r : s.roots)
        CHECK((r.active || r.heldBy >= 0));
    // Workspace roots (root_selection=workspace): attractors and the BFS field over the selector's grid.
    CHECK_FALSE(s.attractors.empty());
    REQUIRE(s.field.has_value());
    CHECK(s.field->cells.size() == std::size_t(s.field->size.prod()));
    CHECK(s.voxelSize == Approx(ARM_VOXEL_SIZE));  // the Panda stands on a fixed base
}

TEST_CASE("The same plan gives the same page, byte for byte", "[view]")
{
    const auto context = shelfQuery();
    const std::string first = planViewHtml(viewOf(*context, plan(*context, "MGS")));
    const std::string second = planViewHtml(viewOf(*context, plan(*context, "MGS")));
    CHECK(first.size() == second.size());
    CHECK(first == second);
}

TEST_CASE("WAStar: states by creation order, expanded ones known as parents", "[view]")
{
    const auto context = shelfQuery();
    const Run run = plan(*context, "WAStar", {"weight=50"});
    REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    const SearchLayers& s = viewOf(*context, run).search;
    CHECK(s.colourBy == "order");
    CHECK(s.roots.empty());
    CHECK(s.attractors.empty());
    CHECK_FALSE(s.field.has_value());
    CHECK(s.merges == -1);
    REQUIRE(s.expanded.size() == s.stateCount());
    CHECK(s.expandedBy.empty());
    // Node ids, each once: the order the lattice created them.
    std::vector<std::uint32_t> order = s.order;
    std::sort(order.begin(), order.end());
    CHECK(std::adjacent_find(order.begin(), order.end()) == order.end());
    CHECK(order.front() == 0);  // the start
}

TEST_CASE("A failed run shows the search and says there is no path", "[view]")
{
    const auto context = shelfQuery();
    const Run run = plan(*context, "MGS", {"max_nodes=300"});
    REQUIRE(run.status != ob::PlannerStatus::EXACT_SOLUTION);
    const PlanViewData view = viewOf(*context, run);
    CHECK_FALSE(view.solved);
    REQUIRE_FALSE(view.notes.empty());
    CHECK(view.notes.front().rfind(run.path ? "approximate path" : "no path", 0) == 0);
    CHECK(view.search.stateCount() > 0);
    CHECK_FALSE(view.startPoses.empty());
    CHECK_FALSE(view.goalPoses.empty());
}

TEST_CASE("A scene without obstacles and a robot without collision geometry get a note", "[view]")
{
    const auto empty = shelfQuery("");
    const PlanViewData bare = viewOf(*empty, plan(*empty, "WAStar", {"weight=50"}, 5.0));
    CHECK(bare.obstacles.empty());
    CHECK(std::find(bare.notes.begin(), bare.notes.end(), "the scene has no obstacles") != bare.notes.end());
    CHECK(std::find(bare.notes.begin(), bare.notes.end(),
                    "robot 'panda' has no meshes: its collision primitives are drawn") != bare.notes.end());

    std::string urdf = ompl_mgs_test::tinyArmUrdf();
    for (std::size_t at = urdf.find("<collision>"); at != std::string::npos; at = urdf.find("<collision>"))
        urdf.erase(at, urdf.find("</collision>", at) + 12 - at);
    const auto ghost = RobotModel::fromStrings(urdf, ompl_mgs_test::tinyArmSrdf(), PackageResolver(), ".");
    MotionPlanRequest request = ompl_mgs_test::armRequest("arm", {0.0, 0.0, 0.0});
    request.goals.push_back({"", {{"joint1", 1.0}}, {}, {}});
    const auto context =
        ProblemContext::build(ghost, PlanningScene(), "", request, "request.yaml", "", PackageResolver());
    const PlanViewData view = viewOf(*context, plan(*context, "WAStar", {}, 5.0));
    CHECK(view.solved);
    CHECK(std::find(view.notes.begin(), view.notes.end(),
                    "robot 'tiny_arm' has no collision geometry: its links are drawn as a skeleton") !=
          view.notes.end());
    CHECK(view.shapes.empty());
    CHECK(view.links.size() == 4);
    CHECK(view.frameCount() > 1);
}

TEST_CASE("A saved plan: joint names mapped by name, mismatches named", "[view]")
{
    const auto context = shelfQuery();
    const std::string file = tempFile("plan.json");
    const auto write = [&](const std::string& names, const std::string& rows)
    {
        std::ofstream(file) << "{\"status\": \"Exact solution\", \"exact\": true, \"planner\": \"MGS\",\n"
                               " \"joint_names\": ["
                            << names << "],\n \"path\": [" << rows
                            << "],\n \"counters\": {\"expansions INTEGER\": \"5\"}}\n";
    };
    const std::string joints =
        "\"panda_joint7\", \"panda_joint1\", \"panda_joint2\", \"panda_joint3\", \"panda_joint4\", "
        "\"panda_joint5\", \"panda_joint6\"";
    // The request's start, then joint 1 at 0.3: columns in another order than the group's.
    std::vector<double> q;
    context->space->copyToReals(q, context->start.get());
    const auto row = [&](double joint1)
    {
        std::ostringstream text;
        text << std::setprecision(17) << "[" << q[6] << ", " << joint1;
        for (std::size_t k = 1; k < 6; ++k)
            text << ", " << q[k];
        return text.str() + "]";
    };
    write(joints, row(q[0]) + ", " + row(0.3));
    const PlanViewData view = makeSavedPlanView(*context, file);
    CHECK(view.solved);
    CHECK(view.planner == "MGS");
    CHECK(view.counters == std::vector<std::pair<std::string, std::string>>{{"expansions", "5"}});
    REQUIRE(view.waypointFrames.size() == 2);
    std::vector<double> full = context->startPositions;
    full[static_cast<std::size_t>(context->robot->variableIndex("panda_joint1"))] = 0.3;
    const auto tip = static_cast<std::size_t>(context->robot->linkIndex(view.endEffector));
    CHECK(near(posed(view.pathPoses, view.links.size(), view.waypointFrames[1], tip),
               linkPosition(*context, full, view.endEffector)));
    CHECK(view.search.stateCount() == 0);
    // Without a request the start comes from the scene, and the page says there is no goal.
    ProblemFiles files;
    files.urdf = SOURCE + "/robots/panda/panda.urdf";
    files.srdf = SOURCE + "/robots/panda/panda.srdf";
    files.group = "panda_arm";
    const PlanViewData noRequest = makeSavedPlanView(*ProblemContext::load(files), file);
    CHECK(std::find(noRequest.notes.begin(), noRequest.notes.end(), "the request has no goal") !=
          noRequest.notes.end());
    CHECK(noRequest.goalPoses.empty());

    using test::inputErrorOf;
    write("\"panda_joint1\", \"elbow\"", "");
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); })
              .find(file + ": joint_names[1]: 'elbow' is not a joint of "
                           "group 'panda_arm' of robot 'panda'") == 0);
    write("\"panda_joint1\", \"panda_joint2\"", "");
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }) ==
          file +
              ": joint_names: lacks joints of group 'panda_arm': panda_joint3, panda_joint4, panda_joint5, "
              "panda_joint6, "
              "panda_joint7");
    write(joints + ", \"panda_joint1\"", "");
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }) ==
          file + ": joint_names[7]: 'panda_joint1' appears twice");
    write(joints, "[0, 0, 0, 0, 0, 0, 0], [1, 2, 3]");
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }) ==
          file + ": path[1]: expected 7 numbers, one per joint name");
    write(joints, "[0, 0, 0, null, 0, 0, 0]");
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }) ==
          file + ": path[0]: value 3 is not a number");
    std::ofstream(file) << "[1, 2";
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }).rfind(file + ": not a plan file", 0) == 0);
    std::filesystem::remove(file);
    CHECK(inputErrorOf([&] { makeSavedPlanView(*context, file); }) == file + ": cannot read the plan file");
}
