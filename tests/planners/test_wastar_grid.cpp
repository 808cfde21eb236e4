// WAStar and FocalSearch on occupancy grids, checked against an exact Dijkstra over the same moves.

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "support/GridProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    // Configures a lattice planner for a grid: unit resolution, the grid's moves, goals reached by moves
    // only.
    void configureForGrid(LatticePlannerBase& planner, const std::vector<MotionPrimitive>& moves)
    {
        planner.setResolution("1");
        planner.setPrimitives(moves);
        planner.setGoalThreshold(0.0);
    }

    struct Outcome
    {
        ob::PlannerStatus status;
        double cost = 0.0;
        std::vector<std::vector<double>> states;
    };

    // Path cost in the primitives' units: uniform = number of moves, length = Euclidean length.
    Outcome run(ob::Planner& planner, const GridProblem& problem, bool lengthCosts, double seconds = 10.0)
    {
        planner.setProblemDefinition(problem.pdef);
        planner.setup();
        Outcome out;
        out.status = planner.solve(seconds);
        if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            auto path = problem.pdef->getSolutionPath()->as<og::PathGeometric>();
            out.cost = lengthCosts ? path->length() : static_cast<double>(path->getStateCount() - 1);
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                std::vector<double> v;
                problem.si->getStateSpace()->copyToReals(v, path->getState(i));
                out.states.push_back(v);
            }
        }
        return out;
    }

    Cell freeCell(OccupancyGrid& grid, const Cell& c)
    {
        grid.setBlocked(c, false);
        return c;
    }
}  // namespace

TEST_CASE("WAStar w=1 finds the hand-computed optimum on an ASCII map", "[planners][wastar]")
{
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S....",  //
                                                "####.",  //
                                                "G....",  //
                                                ".####",  //
                                                "....."},
                                               &s, &g);
    const auto problem = makeGridProblem(grid, s, g);
    const auto moves = gridPrimitives(GridConnectivity::Four, false);
    REQUIRE(gridDijkstra(grid, s, g, moves).value() == Approx(10.0));
    auto planner = std::make_shared<WAStar>(problem.si);
    configureForGrid(*planner, moves);
    planner->setWeight(1.0);
    const Outcome out = run(*planner, problem, false);
    REQUIRE(out.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(out.cost == 10.0);
    CHECK(out.states.front() == std::vector<double>{0.0, 0.0});
    CHECK(out.states.back() == std::vector<double>{0.0, 2.0});
}

TEST_CASE("WAStar matches Dijkstra with w = 1 and stays within w times it", "[planners][wastar]")
{
    struct Mode
    {
        GridConnectivity connectivity;
        bool lengthCosts;
    };
    const Mode modes[] = {
        {GridConnectivity::Four, false}, {GridConnectivity::Eight, true}, {GridConnectivity::Eight, false}};
    int solved = 0, unsolvable = 0;
    for (bool lazyStates : {false, true})
        for (const Mode& mode : modes)
            for (std::uint32_t seed = 1; seed <= 25; ++seed)
            {
                auto grid = OccupancyGrid::random(2, 18, 14, 1, 0.3, seed);
                const Cell s = freeCell(grid, {0, 0, 0});
                const Cell g = freeCell(grid, {17, 13, 0});
                const auto moves = gridPrimitives(mode.connectivity, mode.lengthCosts);
                const auto optimum = gridDijkstra(grid, s, g, moves);
                for (double w : {1.0, 1.5, 3.0})
                {
                    const auto problem = makeGridProblem(grid, s, g);
                    auto planner = std::make_shared<WAStar>(problem.si);
                    configureForGrid(*planner, moves);
                    planner->setEdgeCost(mode.lengthCosts ? "length" : "uniform");
                    planner->setWeight(w);
                    planner->setLazyStates(lazyStates);
                    const Outcome out = run(*planner, problem, mode.lengthCosts);
                    INFO("seed " << seed << " w " << w << " length " << mode.lengthCosts << " lazy states "
                                 << lazyStates);
                    if (!optimum)
                    {
                        CHECK(out.status == ob::PlannerStatus::ABORT);
                        ++unsolvable;
                        continue;
                    }
                    REQUIRE(out.status == ob::PlannerStatus::EXACT_SOLUTION);
                    ++solved;
                    if (w == 1.0)
                        CHECK(out.cost == Approx(*optimum).epsilon(1e-12));
                    else
                        CHECK(out.cost <= w * *optimum + 1e-9);
                    CHECK(out.cost >= *optimum - 1e-9);
                }
            }
    // The seeds must exercise both outcomes, or the test proves little.
    CHECK(solved > 50);
    CHECK(unsolvable > 0);
}

TEST_CASE("FocalSearch stays within epsilon times the optimum", "[planners][focal]")
{
    int solved = 0;
    for (std::uint32_t seed = 100; seed < 130; ++seed)
    {
        auto grid = OccupancyGrid::random(2, 16, 16, 1, 0.25, seed);
        const Cell s = freeCell(grid, {0, 15, 0});
        const Cell g = freeCell(grid, {15, 0, 0});
        const auto moves = gridPrimitives(GridConnectivity::Eight, true);
        const auto optimum = gridDijkstra(grid, s, g, moves);
        for (double eps : {1.0, 1.2, 2.0})
            for (bool lazyStates : {false, true})
            {
                const auto problem = makeGridProblem(grid, s, g);
                auto planner = std::make_shared<FocalSearch>(problem.si);
                configureForGrid(*planner, moves);
                planner->setEpsilon(eps);
                planner->setLazyStates(lazyStates);
                const Outcome out = run(*planner, problem, true);
                INFO("seed " << seed << " eps " << eps << " lazy states " << lazyStates);
                if (!optimum)
                {
                    CHECK(out.status == ob::PlannerStatus::ABORT);
                    continue;
                }
                REQUIRE(out.status == ob::PlannerStatus::EXACT_SOLUTION);
                ++solved;
                CHECK(out.cost <= eps * *optimum + 1e-9);
                if (eps == 1.0)
                    CHECK(out.cost == Approx(*optimum).epsilon(1e-12));
            }
    }
    CHECK(solved > 80);
}
