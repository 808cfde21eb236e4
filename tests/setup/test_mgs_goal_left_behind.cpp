// With lazy edges a merge can hand on only part of the absorbed sub-graph: a state every stored way to which
// fails once checked stays behind. When that state is the goal, the absorbed graph's search from the goal is
// gone with it, and the anchor reaches an off-lattice goal only from within two primitives of it. On
// panda_shelf 60 (meshed Panda, 1 cm padding, MGS's defaults) the anchor then searched the goal's workspace
// cell for the whole 5 s (45,000+ expansions there). MGS now begins the goal's search again instead
// (MgsSearch::merge, stats goalSearchesRestarted; docs/mgs.md, "Known weaknesses").

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/planners/MGS.h>

#include <catch2/catch.hpp>
#include <string>

#include "RobotQueries.h"

TEST_CASE("MGS: a goal a merge leaves behind gets its search again, and the query is solved", "[setup][mgs]")
{
    const auto context = setup_test::meshedPandaQuery("panda_shelf", "0060");
    // An expansion budget, not a time limit: the same outcome on any machine.
    const auto planner =
        setup_test::plannerFor("MGS", context, {{"max_expansions", "20000"}}, "panda_hand");
    REQUIRE(planner->as<ompl_mgs::MGS>()->getRootSelection() == "retreat");  // the default on a robot
    const ompl::base::PlannerStatus status =
        planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
    REQUIRE(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK(std::stoul(setup_test::property(*planner, "goal_searches_restarted INTEGER")) >= 1);
    const auto path =
        planner->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    CHECK(path->check());
    CHECK(context->si->distance(path->getState(path->getStateCount() - 1),
                                context->jointGoals.front().get()) == 0.0);
}
