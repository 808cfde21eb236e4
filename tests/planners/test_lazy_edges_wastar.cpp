// Lazy edge evaluation in the single-search lattice planners (WAStar, FocalSearch) on thin-wall grids:
// lazy on and off both return checked paths within the bound of the exact optimum (walls included), agree on
// unsolvable problems, are deterministic, and lazy needs fewer motion checks where few edges are blocked.

#include <ompl/base/PlannerData.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "support/GridProblem.h"
#include "support/ThinWallGrid.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    struct LazyRun
    {
        ob::PlannerStatus status;
        std::vector<std::vector<double>> states;
        double cost{0.0};
        std::uint64_t motionChecks{0};
        std::uint64_t invalidEdges{0};
    };

    double moveCost(const std::vector<double>& a, const std::vector<double>& b,
                    const std::vector<MotionPrimitive>& moves)
    {
        for (const auto& p : moves)
            if (b[0] - a[0] == p.delta[0] && b[1] - a[1] == p.delta[1])
                return p.cost;
        FAIL("a path edge is not a primitive move");
        return 0.0;
    }

    // Solves with a fresh planner and checks every returned edge with the problem's own validator.
    template <class Planner>
    LazyRun solveThinWall(const ThinWallCase& c, bool lazy, const std::vector<MotionPrimitive>& moves,
                          double bound)
    {
        ThinWallProblem problem = makeThinWallProblem(c.grid, c.start, c.goal);
        auto planner = std::make_shared<Planner>(problem.si);
        planner->setResolution("1");
        planner->setPrimitives(moves);
        planner->setGoalThreshold(0.0);
        planner->setLazyEdges(lazy);
        if constexpr (std::is_same_v<Planner, WAStar>)
            planner->setWeight(bound);
        else
            planner->setEpsilon(bound);
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        LazyRun run;
        run.status = planner->solve(20.0);
        run.motionChecks = planner->motionChecks();
        run.invalidEdges = planner->lazyInvalidEdges();
        CHECK(problem.validator->calls() == run.motionChecks);
        if (run.status != ob::PlannerStatus::EXACT_SOLUTION)
            return run;
        run.states = checkedSolutionStates(problem);
        for (std::size_t i = 1; i < run.states.size(); ++i)
            run.cost += moveCost(run.states[i - 1], run.states[i], moves);
        return run;
    }
}  // namespace

TEST_CASE("WAStar lazy edges: a thin wall forces the exact detour", "[planners][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    // The only way round the wall is at y = 4: the Dijkstra value is the truth, above the free-space 5.
    const ThinWallCase c = detourCase(moves);
    for (bool lazy : {false, true})
    {
        const LazyRun run = solveThinWall<WAStar>(c, lazy, moves, 1.0);
        REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(run.cost == Approx(*c.optimum).epsilon(1e-12));
        if (lazy)
            CHECK(run.invalidEdges > 0);  // the wall was met lazily, not just avoided
        else
            CHECK(run.invalidEdges == 0);
    }
}

TEST_CASE("WAStar and FocalSearch lazy edges: bound, validity, unsolvable, determinism on random thin walls",
          "[planners][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    int solved = 0;
    int unsolvable = 0;
    int withInvalid = 0;
    for (std::uint32_t seed = 1; seed <= 20; ++seed)
    {
        const ThinWallCase c = randomWallsCase(seed, moves);
        const auto& optimum = c.optimum;
        for (double bound : {1.0, 2.0})
        {
            for (bool lazy : {false, true})
            {
                const LazyRun w = solveThinWall<WAStar>(c, lazy, moves, bound);
                const LazyRun f = solveThinWall<FocalSearch>(c, lazy, moves, bound);
                for (const LazyRun* run : {&w, &f})
                {
                    INFO("seed " << seed << " bound " << bound << " lazy " << lazy);
                    REQUIRE((run->status == ob::PlannerStatus::EXACT_SOLUTION) == optimum.has_value());
                    if (!optimum)
                        continue;
                    CHECK(run->cost <= bound * *optimum + 1e-9);
                    if (bound == 1.0 && run == &w)
                        CHECK(run->cost == Approx(*optimum).epsilon(1e-12));
                }
                if (lazy)
                {
                    // Same input, same output bit for bit.
                    const LazyRun again = solveThinWall<WAStar>(c, lazy, moves, bound);
                    CHECK(again.states == w.states);
                    CHECK(again.motionChecks == w.motionChecks);
                    withInvalid += w.invalidEdges > 0 ? 1 : 0;
                }
                solved += optimum ? 1 : 0;
                unsolvable += optimum ? 0 : 1;
            }
        }
    }
    // The seeds cover both kinds of problem, and lazy search met walls on some of them.
    CHECK(solved > 0);
    CHECK(unsolvable > 0);
    CHECK(withInvalid > 0);
}

TEST_CASE("WAStar lazy edges: a goal boxed in by thin walls has no solution", "[planners][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    // Goal (4, 4) inside a closed square of walls; every lattice point stays a valid state.
    const ThinWallCase c = boxedGoalCase(moves);
    for (bool lazy : {false, true})
    {
        const LazyRun w = solveThinWall<WAStar>(c, lazy, moves, 2.0);
        CHECK(w.status != ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(w.status != ob::PlannerStatus::TIMEOUT);
        const LazyRun f = solveThinWall<FocalSearch>(c, lazy, moves, 2.0);
        CHECK(f.status != ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(f.status != ob::PlannerStatus::TIMEOUT);
    }
}

TEST_CASE("WAStar lazy edges: fewer motion checks than eager on an open grid", "[planners][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const ThinWallCase c = openCase(moves);
    for (double weight : {1.0, 3.0})
    {
        const LazyRun eager = solveThinWall<WAStar>(c, false, moves, weight);
        const LazyRun lazy = solveThinWall<WAStar>(c, true, moves, weight);
        REQUIRE(eager.status == ob::PlannerStatus::EXACT_SOLUTION);
        REQUIRE(lazy.status == ob::PlannerStatus::EXACT_SOLUTION);
        INFO("weight " << weight << ": eager " << eager.motionChecks << ", lazy " << lazy.motionChecks);
        CHECK(lazy.motionChecks < eager.motionChecks);
        CHECK(lazy.invalidEdges == 0);
        CHECK(lazy.cost == Approx(eager.cost).epsilon(1e-12));
    }
}

TEST_CASE("lazy_edges is a declared parameter of every lattice planner", "[planners][lazy]")
{
    const ThinWallProblem problem = makeThinWallProblem(ThinWallGrid(3, 3, {}), {0, 0, 0}, {2, 2, 0});
    WAStar w(problem.si);
    FocalSearch f(problem.si);
    REQUIRE(w.params().hasParam("lazy_edges"));
    REQUIRE(f.params().hasParam("lazy_edges"));
    REQUIRE(w.params().setParam("lazy_edges", "1"));
    CHECK(w.getLazyEdges());
    REQUIRE(w.params().setParam("lazy_edges", "0"));
    CHECK_FALSE(w.getLazyEdges());
}
