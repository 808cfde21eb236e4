// Heuristic choices of the lattice planners (joint, task space, user) and 3D grids against Dijkstra.

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>

#include "support/GridProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    void gridSetup(LatticePlannerBase& p, const GridProblem& problem, GridConnectivity c)
    {
        p.setResolution("1");
        p.setPrimitives(gridPrimitives(c, true));
        p.setGoalThreshold(0.0);
        p.setProblemDefinition(problem.pdef);
        p.setup();
    }
}  // namespace

TEST_CASE("WAStar w = 1 on 26-connected 3D grids matches Dijkstra", "[planners][3d]")
{
    quietOmplLogs();
    int solved = 0;
    for (std::uint32_t seed = 200; seed < 215; ++seed)
    {
        auto grid = OccupancyGrid::random(3, 8, 8, 8, 0.35, seed);
        grid.setBlocked({0, 0, 0}, false);
        grid.setBlocked({7, 7, 7}, false);
        const auto optimum =
            gridDijkstra(grid, {0, 0, 0}, {7, 7, 7}, gridPrimitives(GridConnectivity::TwentySix, true));
        const auto problem = makeGridProblem(grid, {0, 0, 0}, {7, 7, 7});
        WAStar planner(problem.si);
        planner.setWeight(1.0);
        gridSetup(planner, problem, GridConnectivity::TwentySix);
        const ob::PlannerStatus status = planner.solve(10.0);
        INFO("seed " << seed);
        if (!optimum)
        {
            CHECK(status == ob::PlannerStatus::ABORT);
            continue;
        }
        REQUIRE(status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(problem.pdef->getSolutionPath()->length() == Approx(*optimum).epsilon(1e-12));
        ++solved;
    }
    CHECK(solved > 5);
}

TEST_CASE("task-space and user heuristics", "[planners][heuristic]")
{
    quietOmplLogs();
    auto grid = OccupancyGrid::random(2, 20, 20, 1, 0.25, 77);
    grid.setBlocked({0, 0, 0}, false);
    grid.setBlocked({19, 19, 0}, false);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const double optimum = gridDijkstra(grid, {0, 0, 0}, {19, 19, 0}, moves).value();

    {
        // FOCAL ordered by the end-effector distance: still within epsilon of the optimum.
        const auto problem = makeGridProblem(grid, {0, 0, 0}, {19, 19, 0});
        FocalSearch focal(problem.si);
        focal.setTaskSpaceProvider(std::make_shared<GridPointProvider>());
        focal.setEpsilon(1.5);
        gridSetup(focal, problem, GridConnectivity::Eight);
        REQUIRE(focal.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(problem.pdef->getSolutionPath()->length() <= 1.5 * optimum + 1e-9);
    }
    {
        // WAStar with heuristic "task": here the task-space distance equals the joint one, so w = 1 is
        // optimal.
        const auto problem = makeGridProblem(grid, {0, 0, 0}, {19, 19, 0});
        WAStar wastar(problem.si);
        wastar.setTaskSpaceProvider(std::make_shared<GridPointProvider>());
        wastar.setHeuristicName("task");
        wastar.setWeight(1.0);
        gridSetup(wastar, problem, GridConnectivity::Eight);
        REQUIRE(wastar.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(problem.pdef->getSolutionPath()->length() == Approx(optimum).epsilon(1e-12));
    }
    std::uint64_t dijkstraExpansions = 0, astarExpansions = 0;
    {
        // A zero user heuristic turns WAStar into Dijkstra: optimal, with more expansions than A*.
        const auto problem = makeGridProblem(grid, {0, 0, 0}, {19, 19, 0});
        WAStar dijkstra(problem.si);
        dijkstra.setHeuristic([](const ob::State*) { return 0.0; });
        CHECK(dijkstra.getHeuristicName() == "user");
        dijkstra.setWeight(1.0);
        gridSetup(dijkstra, problem, GridConnectivity::Eight);
        REQUIRE(dijkstra.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(problem.pdef->getSolutionPath()->length() == Approx(optimum).epsilon(1e-12));
        dijkstraExpansions = dijkstra.expansions();
    }
    {
        const auto problem = makeGridProblem(grid, {0, 0, 0}, {19, 19, 0});
        WAStar astar(problem.si);
        astar.setWeight(1.0);
        gridSetup(astar, problem, GridConnectivity::Eight);
        REQUIRE(astar.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        astarExpansions = astar.expansions();
    }
    CHECK(astarExpansions < dijkstraExpansions);

    // "task" without a provider is a setup error naming the parameter.
    const auto problem = makeGridProblem(grid, {0, 0, 0}, {19, 19, 0});
    WAStar bad(problem.si);
    bad.setHeuristicName("task");
    bad.setProblemDefinition(problem.pdef);
    try
    {
        bad.setup();
        FAIL("heuristic task accepted without a provider");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "WAStar: heuristic");
    }
}
