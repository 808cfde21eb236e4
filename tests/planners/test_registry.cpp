// PlannerRegistry lookups and KEY=VALUE parameter application.

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>

#include "support/GridProblem.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

TEST_CASE("the default registry holds our planners and OMPL's, found case-insensitively", "[registry]")
{
    const auto problem = makeGridProblem(OccupancyGrid(2, 5, 5), {0, 0, 0}, {4, 4, 0});
    PlannerRegistry registry = PlannerRegistry::withDefaults();
    // The lead registers MGS first; then our baselines and OMPL's planners.
    const std::vector<std::string> expected{"MGS",    "WAStar", "FocalSearch", "MHAStar", "RRTConnect",
                                            "BiTRRT", "PRM",    "RRT",         "BiEST",   "RRTstar"};
    for (const auto& name : expected)
    {
        auto planner = registry.create(name, problem.si);
        REQUIRE(planner);
        CHECK(planner->getName() == name);
    }
    CHECK(registry.create("wastar", problem.si)->getName() == "WAStar");
    CHECK(registry.create("RRTCONNECT", problem.si)->getName() == "RRTConnect");
    try
    {
        registry.create("NoSuchPlanner", problem.si);
        FAIL("unknown planner accepted");
    }
    catch (const InputError& e)
    {
        CHECK_THAT(e.what(), Catch::Contains("NoSuchPlanner") && Catch::Contains("RRTConnect, BiTRRT"));
    }
    // Registering more (the lead adds MGS this way); a second add with another case replaces.
    registry.add("MyPlanner", [](const ob::SpaceInformationPtr& si) { return std::make_shared<WAStar>(si); });
    CHECK(registry.contains("myplanner"));
    registry.add("MYPLANNER", [](const ob::SpaceInformationPtr& si)
                 { return std::make_shared<ompl::geometric::RRTConnect>(si); });
    CHECK(registry.names().size() == expected.size() + 1);
    CHECK(registry.create("MyPlanner", problem.si)->getName() == "RRTConnect");
}

TEST_CASE("applyPlannerParams sets values and names unknown keys with the valid ones", "[registry]")
{
    const auto problem = makeGridProblem(OccupancyGrid(2, 5, 5), {0, 0, 0}, {4, 4, 0});
    auto planner = PlannerRegistry::withDefaults().create("WAStar", problem.si);
    applyPlannerParams(*planner, {"weight=3", "resolution=0.5", "edge_cost=uniform"});
    auto* wastar = dynamic_cast<WAStar*>(planner.get());
    REQUIRE(wastar);
    CHECK(wastar->getWeight() == 3.0);
    CHECK(wastar->getResolution() == "0.5");
    CHECK(wastar->getEdgeCost() == "uniform");
    try
    {
        applyPlannerParams(*planner, {"wieght=2"}, "mgs_plan: --param");
        FAIL("unknown key accepted");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "mgs_plan: --param: wieght");
        CHECK_THAT(e.problem(), Catch::Contains("weight") && Catch::Contains("max_nodes"));
    }
    CHECK_THROWS_AS(applyPlannerParams(*planner, {"weight"}), InputError);
    CHECK_THROWS_AS(applyPlannerParams(*planner, {"weight=abc"}), InputError);
    CHECK_THROWS_AS(applyPlannerParams(*planner, {"weight=0.2"}), InputError);
    auto rrt = PlannerRegistry::withDefaults().create("RRTConnect", problem.si);
    applyPlannerParams(*rrt, {"range=0.5"});
    CHECK(rrt->params().getParam("range")->getValue() == "0.5");
}
