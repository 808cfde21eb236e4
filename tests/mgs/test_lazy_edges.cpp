// MGS with lazy edges (successor motions checked when popped; lazy_connect on and off) against eager MGS on
// thin-wall grids: every returned edge passes the validator, the cost stays within epsilon of the exact
// optimum with the walls' edge validity, unsolvable problems stay unsolved, runs repeat bit for bit, and lazy
// needs fewer motion checks on an open grid.

#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "MgsGridHarness.h"
#include "support/ThinWallGrid.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    struct LazyMgsRun
    {
        ob::PlannerStatus status;
        std::vector<std::vector<double>> states;
        double cost{0.0};
        double reportedCost{0.0};
        MgsStats stats;
        std::uint64_t motionChecks{0};
    };

    LazyMgsRun solveMgs(const ThinWallCase& c, bool lazy, const std::vector<MotionPrimitive>& moves,
                        double epsilon, unsigned int m, const std::string& roots = "",
                        bool lazyConnect = false)
    {
        ThinWallProblem problem = makeThinWallProblem(c.grid, c.start, c.goal);
        auto mgs = std::make_shared<MGS>(problem.si);
        configureGridMgs(*mgs, moves, epsilon, m);
        mgs->setLazyEdges(lazy);
        mgs->setLazyConnect(lazyConnect);
        if (!roots.empty())
            mgs->setRoots(roots);
        mgs->setProblemDefinition(problem.pdef);
        mgs->setup();
        LazyMgsRun run;
        run.status = mgs->solve(20.0);
        REQUIRE(mgs->search() != nullptr);
        run.stats = mgs->search()->stats();
        run.motionChecks = mgs->motionChecks();
        CHECK(problem.validator->calls() == run.motionChecks);
        if (run.status != ob::PlannerStatus::EXACT_SOLUTION)
            return run;
        run.reportedCost = mgs->search()->solutionCost();
        run.states = checkedSolutionStates(problem);
        for (std::size_t i = 1; i < run.states.size(); ++i)
            run.cost += edgeCost(run.states[i - 1], run.states[i], moves);
        CHECK(run.reportedCost == Approx(run.cost).epsilon(1e-12).margin(1e-9));
        return run;
    }

    std::string randomRoots(const ThinWallGrid& grid, std::uint32_t seed, int count)
    {
        std::mt19937 rng(seed * 7919u + 3u);
        std::ostringstream text;
        for (int i = 0; i < count; ++i)
        {
            const double u = uniformUnit(rng);
            const double v = uniformUnit(rng);
            text << (i ? ";" : "") << std::floor(u * grid.nx()) << "," << std::floor(v * grid.ny());
        }
        return text.str();
    }
}  // namespace

TEST_CASE("MGS lazy edges: a thin wall forces the exact detour", "[mgs][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const ThinWallCase c = detourCase(moves);
    for (bool lazy : {false, true})
    {
        // m = 1, epsilon = 1: the anchor alone is A*, so the cost is the optimum exactly.
        const LazyMgsRun run = solveMgs(c, lazy, moves, 1.0, 1);
        REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(run.cost == Approx(*c.optimum).epsilon(1e-12));
        CHECK((run.stats.lazyInvalid > 0) == lazy);
        // With a goal root too (bidirectional): never worse than the lattice optimum times epsilon = 1.
        const LazyMgsRun two = solveMgs(c, lazy, moves, 1.0, 2);
        REQUIRE(two.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(two.cost <= *c.optimum + 1e-9);
    }
}

TEST_CASE("MGS lazy edges: bound, validity, unsolvable and determinism on random thin walls", "[mgs][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    int solved = 0;
    int unsolvable = 0;
    int withInvalid = 0;
    std::size_t merges = 0;
    for (std::uint32_t seed = 1; seed <= 20; ++seed)
    {
        const ThinWallCase c = randomWallsCase(seed, moves);
        const auto& optimum = c.optimum;
        const std::string roots = randomRoots(c.grid, seed, 4);
        for (double epsilon : {1.0, 3.0})
        {
            for (unsigned int m : {1u, 2u, 6u})
            {
                for (bool lazy : {false, true})
                {
                    INFO("seed " << seed << " epsilon " << epsilon << " m " << m << " lazy " << lazy);
                    const LazyMgsRun run = solveMgs(c, lazy, moves, epsilon, m, m > 2 ? roots : "");
                    REQUIRE((run.status == ob::PlannerStatus::EXACT_SOLUTION) == optimum.has_value());
                    merges += run.stats.merges;
                    if (optimum)
                    {
                        CHECK(run.cost <= epsilon * *optimum + 1e-9);
                        ++solved;
                    }
                    else
                        ++unsolvable;
                    if (lazy)
                    {
                        // Connect searches lazy too: the same guarantees.
                        const LazyMgsRun all = solveMgs(c, lazy, moves, epsilon, m, m > 2 ? roots : "", true);
                        REQUIRE((all.status == ob::PlannerStatus::EXACT_SOLUTION) == optimum.has_value());
                        if (optimum)
                            CHECK(all.cost <= epsilon * *optimum + 1e-9);
                        withInvalid += run.stats.lazyInvalid > 0 ? 1 : 0;
                        const LazyMgsRun again = solveMgs(c, lazy, moves, epsilon, m, m > 2 ? roots : "");
                        CHECK(again.states == run.states);
                        CHECK(again.motionChecks == run.motionChecks);
                        CHECK(again.stats.expansions == run.stats.expansions);
                    }
                }
            }
        }
    }
    CHECK(solved > 0);
    CHECK(unsolvable > 0);
    CHECK(withInvalid > 0);
    CHECK(merges > 0);
}

TEST_CASE("MGS lazy edges: a goal boxed in by thin walls has no solution", "[mgs][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const ThinWallCase c = boxedGoalCase(moves);
    for (bool lazy : {false, true})
        for (unsigned int m : {1u, 2u, 4u})
        {
            const LazyMgsRun run = solveMgs(c, lazy, moves, 2.0, m, m > 2 ? "7,1;1,7" : "");
            CHECK(run.status != ob::PlannerStatus::EXACT_SOLUTION);
            CHECK(run.status != ob::PlannerStatus::TIMEOUT);
        }
}

TEST_CASE("MGS lazy edges: fewer motion checks than eager on an open grid", "[mgs][lazy]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const ThinWallCase c = openCase(moves);
    for (unsigned int m : {1u, 2u})
    {
        const LazyMgsRun eager = solveMgs(c, false, moves, 2.0, m);
        const LazyMgsRun lazy = solveMgs(c, true, moves, 2.0, m);
        REQUIRE(eager.status == ob::PlannerStatus::EXACT_SOLUTION);
        REQUIRE(lazy.status == ob::PlannerStatus::EXACT_SOLUTION);
        INFO("m " << m << ": eager " << eager.motionChecks << ", lazy " << lazy.motionChecks);
        CHECK(lazy.motionChecks < eager.motionChecks);
        CHECK(lazy.stats.lazyInvalid == 0);
    }
}
