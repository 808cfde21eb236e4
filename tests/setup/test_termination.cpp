// Every phase of our planners honours the termination condition (issue 17): MGS set up as mgs_plan and
// mgs_benchmark set it up (workspace root selection) stops in root selection when the condition fires, and
// the lattice planners stop before their first expansion. Not timed: a condition that is already true must
// end solve() with TIMEOUT before any root is mapped or any state expanded (counters, not clocks).

#include <ompl/base/PlannerData.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/roots/WorkspaceGoalField.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>

#include <catch2/catch.hpp>
#include <string>
#include <tuple>

#include "RobotQueries.h"

using namespace ompl_mgs;

namespace
{
    /// The dense cage scene of the benchmark (its first query), on the Panda without meshes.
    std::shared_ptr<ProblemContext> cageQuery()
    {
        return setup_test::pandaQuery("scenarios/panda_cage", "0001");
    }

    /// A warehouse query of the mobile manipulator: its workspace grid (9 x 10^5 cells) takes a BFS of
    /// about 0.2 s, twenty times a 10 ms limit.
    std::shared_ptr<ProblemContext> warehouseQuery()
    {
        const std::string root = OMPL_MGS_SOURCE_DIR;
        ProblemFiles files;
        files.urdf = root + "/robots/ridgeback_ur10e/ridgeback_ur10e.urdf";
        files.srdf = root + "/robots/ridgeback_ur10e/ridgeback_ur10e.srdf";
        files.scene = root + "/benchmark_configs/scenarios/mm_warehouse/scene0001.yaml";
        files.request = root + "/benchmark_configs/scenarios/mm_warehouse/request0001.yaml";
        return ProblemContext::load(files);
    }

    using setup_test::plannerFor;
    using setup_test::property;
}  // namespace

TEST_CASE("MGS with workspace roots: a fired termination condition ends solve() before any root is mapped",
          "[setup][termination]")
{
    const auto context = cageQuery();
    REQUIRE(context->jointGoals.size() == 1);

    // Without a time limit the cage gives workspace roots (the dense scene the 0.05 s limits overran on).
    {
        const auto planner =
            plannerFor("MGS", context, {{"root_selection", "workspace"}, {"max_expansions", "1"}});
        const auto selector =
            std::dynamic_pointer_cast<WorkspaceRootSelector>(planner->as<MGS>()->getRootSelector());
        REQUIRE(selector);
        planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
        CHECK(!selector->lastStats().stopped);
        CHECK(selector->lastStats().attractorsFound > 0);
        CHECK(planner->as<MGS>()->rootsSelected() > 1);
    }

    // FOCAL without the workspace BFS, so that root selection is the first thing the condition stops (the
    // default's bfs would stop MGS in the heuristic's set-up first: the next case).
    const auto planner = plannerFor(
        "MGS", context, {{"root_selection", "workspace"}, {"focal_heuristic", "joint,joint_clear"}});
    auto* mgs = planner->as<MGS>();
    const auto selector = std::dynamic_pointer_cast<WorkspaceRootSelector>(mgs->getRootSelector());
    REQUIRE(selector);
    const ompl::base::PlannerStatus status =
        planner->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
    CHECK(status == ompl::base::PlannerStatus::TIMEOUT);
    CHECK(selector->lastStats().stopped);
    CHECK(selector->attractors().empty());  // no IK ran
    CHECK(selector->gridSeconds() == 0.0);  // the grid was not even built
    CHECK(mgs->rootsSelected() == 1);       // the goal state, which costs nothing
    CHECK(property(*planner, "expansions INTEGER") == "0");
}

TEST_CASE("MGS with its default FOCAL orders: a fired termination condition ends solve() before the BFS",
          "[setup][termination]")
{
    const auto context = cageQuery();
    const auto planner = plannerFor("MGS", context, {{"root_selection", "workspace"}});
    REQUIRE(planner->as<MGS>()->getFocalHeuristic() == "auto");  // an arm: "bfs"
    const auto selector =
        std::dynamic_pointer_cast<WorkspaceRootSelector>(planner->as<MGS>()->getRootSelector());
    REQUIRE(selector);
    CHECK(planner->solve(ompl::base::PlannerTerminationCondition([] { return true; })) ==
          ompl::base::PlannerStatus::TIMEOUT);
    CHECK(selector->gridSeconds() == 0.0);  // the workspace grid was not built for the heuristic either
    CHECK(selector->attractors().empty());
    CHECK(property(*planner, "expansions INTEGER") == "0");
}

TEST_CASE("WAStar, FocalSearch and MHAStar: a fired termination condition ends solve() at once",
          "[setup][termination]")
{
    const auto context = cageQuery();
    for (const char* name : {"WAStar", "FocalSearch", "MHAStar"})
    {
        INFO(name);
        const auto planner = plannerFor(name, context);
        const ompl::base::PlannerStatus status =
            planner->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
        CHECK(status == ompl::base::PlannerStatus::TIMEOUT);
        CHECK(property(*planner, "expansions INTEGER") == "0");
    }
}

TEST_CASE("The workspace BFS of the bfs heuristics stops with the termination condition",
          "[setup][termination]")
{
    const auto context = warehouseQuery();
    for (const auto& [name, key, value] :
         {std::tuple<const char*, const char*, const char*>{"MGS", "focal_heuristic", "bfs_joint"},
          {"WAStar", "heuristic", "bfs"},
          {"MHAStar", "heuristics", "bfs_joint,task_joint"}})
    {
        INFO(name);
        const auto planner = plannerFor(name, context, {{key, value}}, "tool0");
        auto* lattice = planner->as<LatticePlannerBase>();
        const auto field = std::dynamic_pointer_cast<WorkspaceGoalField>(lattice->getWorkspaceDistance());
        REQUIRE(field);
        // Fires on its third question: the BFS has started and gives up at its next check.
        int asked = 0;
        const ompl::base::PlannerStatus status =
            planner->solve(ompl::base::PlannerTerminationCondition([&] { return ++asked > 2; }));
        CHECK(status == ompl::base::PlannerStatus::TIMEOUT);
        CHECK(property(*planner, "expansions INTEGER") == "0");
        CHECK_FALSE(field->prepared());
        CHECK(field->attractors() == nullptr);
        // The next solve builds it whole and searches.
        planner->clear();
        planner->params().setParam("max_expansions", "1");
        planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
        CHECK(field->prepared());
        CHECK(property(*planner, "expansions INTEGER") != "0");  // it searched (MGS: one round)
    }
}
