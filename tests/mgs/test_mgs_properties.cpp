// MGS properties on many seeded random grids (2D 8-connected, 3D 26-connected) against an exact Dijkstra:
// Theorem 1 (cost <= epsilon * optimal), Theorem 2 (no state expanded more than twice), Theorem 3 (every
// solvable problem solved, every unsolvable one reported as no solution), valid paths whose reported cost is
// the sum of their edge costs, and determinism across runs and planner instances.
#include <ompl_mgs/InputError.h>

#include <limits>
#include <random>

#include "MgsGridHarness.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    struct RandomProblem
    {
        OccupancyGrid grid{2, 1, 1};
        Cell start, goal;
        std::vector<Cell> roots;
    };

    Cell randomFreeCell(const OccupancyGrid& grid, std::mt19937& rng)
    {
        for (;;)
        {
            Cell c;
            c.x = static_cast<int>(rng() % grid.size(0));
            c.y = static_cast<int>(rng() % grid.size(1));
            c.z = grid.dims() == 3 ? static_cast<int>(rng() % grid.size(2)) : 0;
            if (grid.isFree(c))
                return c;
        }
    }

    RandomProblem randomProblem(int dims, std::uint32_t seed, std::size_t rootCount)
    {
        RandomProblem p;
        const int n = dims == 2 ? 28 : 10;
        // Densities around the percolation threshold, so that some problems have no solution.
        const double density2 = 0.25 + 0.1 * (seed % 4);  // 0.25 .. 0.55
        const double density3 = 0.3 + 0.1 * (seed % 4);   // 0.30 .. 0.60
        p.grid = OccupancyGrid::random(dims, n, n, dims == 2 ? 1 : n, dims == 2 ? density2 : density3, seed);
        std::mt19937 rng(seed * 7919u + 1u);
        p.start = randomFreeCell(p.grid, rng);
        do
            p.goal = randomFreeCell(p.grid, rng);
        while (p.goal == p.start);
        if (seed % 5 == 0)
        {
            // Wall the goal in: unsolvable however dense the rest is.
            for (int dz = (dims == 3 ? -1 : 0); dz <= (dims == 3 ? 1 : 0); ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                    {
                        const Cell c{p.goal.x + dx, p.goal.y + dy, p.goal.z + dz};
                        if (p.grid.inside(c) && !(c == p.goal) && !(c == p.start))
                            p.grid.setBlocked(c, true);
                    }
        }
        for (std::size_t i = 0; i < rootCount; ++i)
            p.roots.push_back(randomFreeCell(p.grid, rng));  // some land in pockets cut off from the start
        return p;
    }

    std::string rootsText(const std::vector<Cell>& roots, int dims)
    {
        std::string text;
        for (const Cell& c : roots)
        {
            text += text.empty() ? "" : ";";
            text += std::to_string(c.x) + "," + std::to_string(c.y);
            if (dims == 3)
                text += "," + std::to_string(c.z);
        }
        return text;
    }

    struct Tally
    {
        int solvable = 0;
        int unsolvable = 0;
        int merged = 0;
        unsigned int maxExpansions = 0;
    };

    void checkProblems(int dims, GridConnectivity connectivity, bool lengthCosts,
                       const std::vector<double>& epsilons, unsigned int m, bool reopen, int seeds,
                       Tally& tally, bool lazyStates = false, double connectApproximation = 0.0)
    {
        const auto moves = gridPrimitives(connectivity, lengthCosts);
        for (int seed = 1; seed <= seeds; ++seed)
        {
            const RandomProblem rp = randomProblem(dims, static_cast<std::uint32_t>(seed), m > 2 ? m - 2 : 0);
            const auto optimal = gridDijkstra(rp.grid, rp.start, rp.goal, moves);
            for (double eps : epsilons)
            {
                INFO("dims " << dims << " seed " << seed << " eps " << eps << " m " << m << " reopen "
                             << reopen << " lazy states " << lazyStates << " connect approximation "
                             << connectApproximation);
                const GridProblem problem = makeProblem(rp.grid, rp.start, rp.goal);
                auto mgs = makeGridMgs(problem, moves, eps, m);
                mgs->setReopen(reopen);
                mgs->setLazyStates(lazyStates);
                mgs->setConnectApproximation(connectApproximation);
                if (!rp.roots.empty())
                    mgs->setRoots(rootsText(rp.roots, dims));
                const MgsRun run = solveAndCheck(*mgs, problem, moves);
                if (optimal)
                {
                    REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);  // Theorem 3
                    if (reopen)
                        CHECK(run.reportedCost <= eps * *optimal + 1e-9);  // Theorem 1
                    ++tally.solvable;
                }
                else
                {
                    REQUIRE(run.status == ob::PlannerStatus::ABORT);  // no solution on this lattice
                    ++tally.unsolvable;
                }
                if (!reopen)
                    CHECK(run.maxExpansionsPerState <= 2);  // Theorem 2
                tally.maxExpansions = std::max(tally.maxExpansions, run.maxExpansionsPerState);
                tally.merged += run.merges > 0 ? 1 : 0;
            }
        }
    }
}  // namespace

TEST_CASE("MGS on random 2D 8-connected grids: bound, completeness, valid paths", "[mgs][properties]")
{
    for (bool lengthCosts : {true, false})
        for (unsigned int m : {1u, 2u, 6u})
        {
            Tally tally;
            checkProblems(2, GridConnectivity::Eight, lengthCosts, {1.0, 1.5, 3.0, 50.0}, m, true, 30, tally);
            CHECK(tally.solvable > 0);
            CHECK(tally.unsolvable > 0);
            if (m > 1)
                CHECK(tally.merged > 0);
        }
}

TEST_CASE("MGS with lazy state checks on random grids: bound, completeness, valid paths", "[mgs][properties]")
{
    // Half the cells of these grids are blocked: most generated states are invalid, and with lazy states they
    // are only found out when popped.
    for (bool lengthCosts : {true, false})
        for (unsigned int m : {1u, 2u, 6u})
        {
            Tally tally;
            checkProblems(2, GridConnectivity::Eight, lengthCosts, {1.0, 1.5, 3.0, 50.0}, m, true, 30, tally,
                          true);
            CHECK(tally.solvable > 0);
            CHECK(tally.unsolvable > 0);
            if (m > 1)
                CHECK(tally.merged > 0);
        }
}

TEST_CASE("MGS with approximate TryToConnect queries keeps the bound and completeness", "[mgs][properties]")
{
    // Any frontier state TryToConnect picks gives a checked edge: which one it is changes the merges, never
    // the guarantees.
    Tally tally;
    checkProblems(2, GridConnectivity::Eight, true, {1.0, 1.5, 50.0}, 6, true, 30, tally, false, 2.0);
    checkProblems(2, GridConnectivity::Eight, false, {1.0, 50.0}, 6, true, 30, tally, true, 2.0);
    CHECK(tally.solvable > 0);
    CHECK(tally.unsolvable > 0);
    CHECK(tally.merged > 0);
    const RandomProblem rp = randomProblem(2, 1, 0);
    MGS mgs(makeProblem(rp.grid, rp.start, rp.goal).si);
    CHECK_THROWS_AS(mgs.setConnectApproximation(-1.0), InputError);
    CHECK_THROWS_AS(mgs.setConnectApproximation(std::numeric_limits<double>::infinity()), InputError);
}

TEST_CASE("MGS on random 3D 26-connected grids: bound, completeness, valid paths", "[mgs][properties]")
{
    for (unsigned int m : {1u, 2u, 6u})
    {
        Tally tally;
        checkProblems(3, GridConnectivity::TwentySix, true, {1.0, 2.0, 50.0}, m, true, 16, tally);
        CHECK(tally.solvable > 0);
        CHECK(tally.unsolvable > 0);
    }
}

TEST_CASE("MGS without reopening expands no state more than twice (Theorem 2)", "[mgs][properties]")
{
    Tally tally2, tally3, lazy3;
    checkProblems(2, GridConnectivity::Eight, true, {1.0, 2.0, 50.0}, 6, false, 30, tally2);
    checkProblems(3, GridConnectivity::TwentySix, false, {1.0, 50.0}, 6, false, 16, tally3);
    checkProblems(3, GridConnectivity::TwentySix, true, {1.0, 50.0}, 6, false, 16, lazy3, true);
    CHECK(lazy3.maxExpansions <= 2);
    CHECK(tally2.maxExpansions == 2);  // the bound is reached: merged states are expanded again by the anchor
    CHECK(tally2.unsolvable + tally3.unsolvable > 0);
}

TEST_CASE("MGS is deterministic across runs and planner instances", "[mgs][determinism]")
{
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    for (int seed : {3, 4, 5})
    {
        const RandomProblem rp = randomProblem(2, static_cast<std::uint32_t>(seed), 4);
        std::vector<std::vector<double>> reference;
        std::size_t referenceExpansions = 0;
        for (int instance = 0; instance < 2; ++instance)
        {
            const GridProblem problem = makeProblem(rp.grid, rp.start, rp.goal);
            auto mgs = makeGridMgs(problem, moves, 5.0, 6);
            mgs->setRoots(rootsText(rp.roots, 2));
            for (int repeat = 0; repeat < 2; ++repeat)
            {
                if (repeat > 0)
                {
                    mgs->clear();
                    problem.pdef->clearSolutionPaths();
                }
                const MgsRun run = solveAndCheck(*mgs, problem, moves);
                if (instance == 0 && repeat == 0)
                {
                    reference = run.states;
                    referenceExpansions = run.expansions;
                    continue;
                }
                CHECK(run.states == reference);  // bit for bit (vector<double> ==)
                CHECK(run.expansions == referenceExpansions);
            }
        }
    }
}
