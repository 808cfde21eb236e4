// Randomised cross-check of lazy edges (slow): many thin-wall grids, 4-/8-connected moves, uniform and length
// costs, random start, goal and roots; MGS, WAStar and FocalSearch with lazy_edges on and off. Every answer
// must be a checked path within the bound of the exact optimum, and unsolvable problems must stay unsolved.

#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "MgsGridHarness.h"
#include "support/ThinWallGrid.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    // Solves, checks every edge and returns the path cost (negative: not solved).
    double solveChecked(LatticePlannerBase& planner, const ThinWallProblem& problem,
                        const std::vector<MotionPrimitive>& moves)
    {
        planner.setResolution("1");
        planner.setPrimitives(moves);
        planner.setGoalThreshold(0.0);
        planner.setProblemDefinition(problem.pdef);
        planner.setup();
        const ob::PlannerStatus status = planner.solve(30.0);
        REQUIRE(status != ob::PlannerStatus::TIMEOUT);
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return -1.0;
        auto* path = problem.pdef->getSolutionPath()->as<og::PathGeometric>();
        double cost = 0.0;
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
        {
            const auto a = valuesOf(problem.si, path->getState(i - 1));
            const auto b = valuesOf(problem.si, path->getState(i));
            REQUIRE(problem.grid.segmentFree(a[0], a[1], b[0], b[1]));
            cost += edgeCost(a, b, moves);
        }
        return cost;
    }
}  // namespace

TEST_CASE("lazy edges, randomised: MGS, WAStar and FocalSearch against the exact optimum",
          "[mgs][lazy][slow]")
{
    quietOmplLogs();
    std::mt19937 rng(20261213);
    int solved = 0;
    int unsolvable = 0;
    for (int trial = 0; trial < 600; ++trial)
    {
        const int n = 12 + int(uniformUnit(rng) * 20);
        const int walls = int(uniformUnit(rng) * n * n * 1.1);
        const auto seed = static_cast<std::uint32_t>(rng());
        const bool eight = uniformUnit(rng) < 0.7;
        const bool lengthCosts = uniformUnit(rng) < 0.6;
        const auto moves =
            gridPrimitives(eight ? GridConnectivity::Eight : GridConnectivity::Four, lengthCosts);
        const ThinWallGrid grid = ThinWallGrid::random(n, n, walls, seed);
        Cell start{int(uniformUnit(rng) * n), 0, 0};
        start.y = int(uniformUnit(rng) * n);
        Cell goal{int(uniformUnit(rng) * n), 0, 0};
        goal.y = int(uniformUnit(rng) * n);
        if (start == goal)
            continue;
        const double epsilons[] = {1.0, 1.5, 5.0};
        const double epsilon = epsilons[rng() % 3];
        const unsigned int ms[] = {1, 2, 4, 8};
        const unsigned int m = ms[rng() % 4];
        std::ostringstream roots;
        for (unsigned int i = 0; i + 1 < m; ++i)
        {
            const int x = int(uniformUnit(rng) * n);
            const int y = int(uniformUnit(rng) * n);
            roots << (i ? ";" : "") << x << "," << y;
        }
        const auto optimum = thinWallDijkstra(grid, start, goal, moves);
        INFO("trial " << trial << " n " << n << " walls " << walls << " seed " << seed << " eight " << eight
                      << " length " << lengthCosts << " epsilon " << epsilon << " m " << m << " roots "
                      << roots.str());
        optimum ? ++solved : ++unsolvable;
        for (bool lazy : {false, true})
        {
            INFO("lazy " << lazy);
            const ThinWallProblem p1 = makeThinWallProblem(grid, start, goal);
            MGS mgs(p1.si);
            mgs.setEpsilon(epsilon);
            mgs.setMaxSubgraphs(m);
            mgs.setLazyEdges(lazy);
            mgs.setLazyConnect(lazy && trial % 2 == 1);
            if (m > 2)
                mgs.setRoots(roots.str());
            const double c1 = solveChecked(mgs, p1, moves);
            const ThinWallProblem p2 = makeThinWallProblem(grid, start, goal);
            WAStar wastar(p2.si);
            wastar.setWeight(epsilon);
            wastar.setLazyEdges(lazy);
            const double c2 = solveChecked(wastar, p2, moves);
            const ThinWallProblem p3 = makeThinWallProblem(grid, start, goal);
            FocalSearch focal(p3.si);
            focal.setEpsilon(epsilon);
            focal.setLazyEdges(lazy);
            const double c3 = solveChecked(focal, p3, moves);
            for (double c : {c1, c2, c3})
            {
                REQUIRE((c >= 0.0) == optimum.has_value());
                if (optimum)
                    CHECK(c <= epsilon * *optimum + 1e-9);
            }
            if (optimum && epsilon == 1.0)
                CHECK(c2 == Approx(*optimum).epsilon(1e-12));
        }
    }
    CHECK(solved > 100);
    CHECK(unsolvable > 20);
}
