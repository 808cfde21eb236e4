// MGS expands a goal state as soon as it is in the anchor's FOCAL list (MgsSearch::popAnchor). FOCAL's own
// order can leave it waiting: an arm's `bfs` order is flat over the goal's workspace cell, and once the
// goal's sub-graph has merged into the anchor thousands of states there tie with the goal (first in, first
// out). The hand-made tiny shelf query 1 with the goal as the only root took 36,000+ expansions (timeout at 5
// s) before; any FOCAL state keeps the epsilon bound, so taking the goal first costs nothing.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>

#include <catch2/catch.hpp>
#include <string>

#include "RobotQueries.h"

TEST_CASE("MGS: a goal in FOCAL is expanded first, so the bfs plateau at the goal costs no search",
          "[setup][mgs]")
{
    const auto context = setup_test::pandaQuery("tiny/shelf", "0001");
    const auto planner = setup_test::plannerFor(
        "MGS", context, {{"root_selection", "goal"}, {"max_expansions", "5000"}}, "panda_hand");
    REQUIRE(planner->as<ompl_mgs::MGS>()->getFocalHeuristic() == "auto");  // an arm with a goal root: "bfs"
    const ompl::base::PlannerStatus status =
        planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
    REQUIRE(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK(std::stoul(setup_test::property(*planner, "expansions INTEGER")) < 5000);  // 227 measured
    const auto path =
        planner->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    CHECK(path->check());
    CHECK(context->si->distance(path->getState(path->getStateCount() - 1),
                                context->jointGoals.front().get()) == 0.0);
}

TEST_CASE("MGS: a goal root is the goal node itself, so the searches know it as the goal wherever it goes",
          "[setup][mgs]")
{
    // A copy of the goal beside the goal node was no goal to the anchor: the goal-first rule above did not
    // apply to it, and a merge that handed it on ended nothing.
    const auto context = setup_test::pandaQuery("tiny/shelf", "0001");
    const auto planner =
        setup_test::plannerFor("MGS", context, {{"root_selection", "goal"}, {"max_expansions", "1"}}, "panda_hand");
    planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
    const ompl_mgs::MgsSearch* search = planner->as<ompl_mgs::MGS>()->search();
    REQUIRE(search != nullptr);
    REQUIRE(search->subgraphCount() == 2);
    REQUIRE(search->goalNodes().size() == 1);
    CHECK(search->subgraph(1).root() == search->goalNodes().front());
}
