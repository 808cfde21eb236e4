// MGS on hand-made grids: exact answers, merges through roots, statuses, parameters, planner data.
#include <ompl/base/PlannerData.h>
#include <ompl_mgs/InputError.h>

#include "MgsGridHarness.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    // A wall with one gap; start left, goal right.
    const std::vector<std::string> WALL_MAP = {
        "..........#.........", "..........#.........", "..........#.........", "..S.......#.......G.",
        "..........#.........", "..........#.........", "....................", "..........#.........",
    };
}  // namespace

TEST_CASE("MGS with epsilon 1 finds the optimal cost on an open grid", "[mgs]")
{
    for (bool lengthCosts : {true, false})
    {
        Cell start, goal;
        const auto grid =
            OccupancyGrid::fromAscii({"S.........", "..........", "..........", ".........G"}, &start, &goal);
        const auto moves = gridPrimitives(GridConnectivity::Eight, lengthCosts);
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 1.0, 2);  // anchor + goal: bidirectional
        const MgsRun run = solveAndCheck(*mgs, problem, moves);
        REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
        const double optimal = *gridDijkstra(grid, start, goal, moves);
        // 9 right, 3 down: 3 diagonals and 6 straight moves (or 9 uniform moves).
        CHECK(optimal == Approx(lengthCosts ? 6.0 + 3.0 * std::sqrt(2.0) : 9.0));
        CHECK(run.reportedCost <= optimal + 1e-9);
    }
}

TEST_CASE("MGS merges a root placed in the gap and reports a continuous path", "[mgs]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const GridProblem problem = makeProblem(grid, start, goal);
    auto mgs = makeGridMgs(problem, moves, 10.0, 4);
    mgs->setRoots("10,6");  // the gap
    CHECK(mgs->getRootSelection() == "fixed");
    const MgsRun run = solveAndCheck(*mgs, problem, moves);
    REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(mgs->rootsSelected() == 2);  // the goal and the gap
    CHECK(run.merges >= 1);
    const double optimal = *gridDijkstra(grid, start, goal, moves);
    CHECK(run.reportedCost <= 10.0 * optimal + 1e-9);
    // The path goes through the gap (x = 10 only at y = 6).
    bool throughGap = false;
    for (const auto& s : run.states)
        throughGap = throughGap || (std::lround(s[0]) == 10 && std::lround(s[1]) == 6);
    CHECK(throughGap);
}

TEST_CASE("MGS reports no solution when the goal is walled off", "[mgs]")
{
    Cell start, goal;
    const auto grid =
        OccupancyGrid::fromAscii({"S...#...", "....#...", "....#..G", "....#..."}, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    for (unsigned int m : {1u, 2u, 5u})
    {
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 3.0, m);
        mgs->setRoots("6,0;1,3");  // one root on the goal side, one on the start side
        const MgsRun run = solveAndCheck(*mgs, problem, moves);
        CHECK(run.status == ob::PlannerStatus::ABORT);  // "no solution on this lattice" (INFEASIBLE from 1.6)
        // The anchor exhausted its side: every free cell left of the wall was expanded by some sub-graph.
        CHECK(run.expansions >= 16);
    }
}

TEST_CASE("MGS statuses: invalid start, timeout, node cap", "[mgs]")
{
    Cell start, goal;
    auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    {
        auto blocked = grid;
        blocked.setBlocked(start, true);
        const GridProblem problem = makeProblem(blocked, start, goal);
        auto mgs = makeGridMgs(problem, moves, 2.0, 3);
        CHECK(mgs->solve(1.0) == ob::PlannerStatus::INVALID_START);
    }
    {
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 2.0, 3);
        CHECK(mgs->solve(ob::PlannerTerminationCondition([] { return true; })) == ob::PlannerStatus::TIMEOUT);
        // The second solve continues the same search and finishes it.
        CHECK(mgs->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    }
    {
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 2.0, 3);
        mgs->setMaxNodes(20);
        CHECK(mgs->solve(10.0) == ob::PlannerStatus::ABORT);
        CHECK(mgs->search()->nodes().size() >= 20);
    }
}

TEST_CASE("MGS clear() forgets the search and a new solve() gives the same answer", "[mgs]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, false);
    const GridProblem problem = makeProblem(grid, start, goal);
    auto mgs = makeGridMgs(problem, moves, 5.0, 3);
    mgs->setRoots("10,6");
    const MgsRun first = solveAndCheck(*mgs, problem, moves);
    REQUIRE(first.status == ob::PlannerStatus::EXACT_SOLUTION);
    // Solving again without clear() returns the same solution without searching.
    const std::size_t expansions = mgs->search()->stats().expansions;
    CHECK(mgs->solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(mgs->search()->stats().expansions == expansions);
    mgs->clear();
    CHECK(mgs->search() == nullptr);
    problem.pdef->clearSolutionPaths();
    const MgsRun second = solveAndCheck(*mgs, problem, moves);
    REQUIRE(second.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(second.states == first.states);
    CHECK(second.expansions == first.expansions);
}

TEST_CASE("MGS planner data: counters, vertices tagged by sub-graph", "[mgs]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const GridProblem problem = makeProblem(grid, start, goal);
    auto mgs = makeGridMgs(problem, moves, 10.0, 4);
    mgs->setRoots("10,6");
    mgs->setMaxNodes(100000);
    REQUIRE(mgs->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(mgs->getName() == "MGS");
    ob::PlannerData data(problem.si);
    mgs->getPlannerData(data);
    for (const char* key :
         {"expansions INTEGER", "anchor_expansions INTEGER", "connect_expansions INTEGER", "merges INTEGER",
          "subgraphs INTEGER", "connect_attempts INTEGER", "state_checks INTEGER", "motion_checks INTEGER",
          "nodes INTEGER", "time_expand REAL", "time_connect REAL", "time_merge REAL",
          "time_bookkeeping REAL", "root_selection_time REAL"})
    {
        INFO(key);
        REQUIRE(data.properties.count(key) == 1);
        CHECK(data.properties[key].find_first_of(",;") == std::string::npos);
    }
    CHECK(data.properties.count("collision_checks INTEGER") == 0);  // each counter once
    CHECK(data.properties["motion_checks INTEGER"] == std::to_string(mgs->motionChecks()));
    CHECK(data.properties["state_checks INTEGER"] == std::to_string(mgs->stateChecks()));
    const auto& stats = mgs->search()->stats();
    CHECK(std::stoul(data.properties["subgraphs INTEGER"]) == 3);
    CHECK(stats.expansions == stats.anchorExpansions + stats.connectExpansions);
    CHECK(data.properties["expansions INTEGER"] == std::to_string(stats.expansions));
    CHECK(data.numStartVertices() == 1);
    CHECK(data.numGoalVertices() == 1);
    std::size_t members = 0;
    for (std::size_t i = 0; i < mgs->search()->subgraphCount(); ++i)
        if (mgs->search()->subgraph(i).active())
            members += mgs->search()->subgraph(i).members().size();
    CHECK(data.numVertices() <= members);
    CHECK(data.numVertices() > 10);
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const int tag = data.getVertex(i).getTag();
        REQUIRE(tag >= 0);
        REQUIRE(static_cast<std::size_t>(tag) < mgs->search()->subgraphCount());
        CHECK(mgs->search()->subgraph(tag).active());
    }
}

TEST_CASE("MGS parameters are validated and settable as strings", "[mgs]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const GridProblem problem = makeProblem(grid, start, goal);
    MGS mgs(problem.si);
    CHECK(mgs.getEpsilon() == 50.0);
    CHECK(mgs.getMaxSubgraphs() == 10);
    CHECK(mgs.getRootSelection() == "goal");
    CHECK_THROWS_AS(mgs.setEpsilon(0.5), InputError);
    CHECK_THROWS_AS(mgs.setMaxSubgraphs(0), InputError);
    CHECK_THROWS_AS(mgs.setMaxSubgraphs(65), InputError);
    CHECK_THROWS_AS(mgs.setRootSelection("workspace"), InputError);  // no workspace selector installed
    CHECK_THROWS_AS(mgs.setRoots("1,2;3,x"), InputError);
    CHECK(mgs.params().setParam("epsilon", "3.5"));
    CHECK(mgs.getEpsilon() == 3.5);
    CHECK(mgs.params().setParam("max_subgraphs", "5"));
    CHECK(mgs.getMaxSubgraphs() == 5);
    CHECK(mgs.params().setParam("roots", "1,2;3,4"));
    CHECK(mgs.getFixedRoots() == std::vector<std::vector<double>>{{1, 2}, {3, 4}});
    CHECK(mgs.getRootSelection() == "fixed");
    CHECK(mgs.params().setParam("root_selection", "none"));
    CHECK(mgs.getRootSelection() == "none");
    CHECK(mgs.params().setParam("connect_radius", "2.5"));
    CHECK(mgs.getConnectRadius() == 2.5);
}

TEST_CASE("MGS with roots in pockets cut off from the start still returns a valid path", "[mgs]")
{
    // Two sealed pockets (top left, bottom right) hold roots that can never connect; one root is useful.
    const std::vector<std::string> map = {
        "#####...............", "#...#...............", "#...#.......#.......",
        "#####.......#.......", "..S.........#.....G.", "............#.......",
        "............#..#####", "...............#...#", "...............#####",
    };
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(map, &start, &goal);
    for (bool lengthCosts : {true, false})
    {
        const auto moves = gridPrimitives(GridConnectivity::Eight, lengthCosts);
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 2.0, 5);
        mgs->setRoots("2,2;17,7;12,7");
        const MgsRun run = solveAndCheck(*mgs, problem, moves);  // checks continuity and cost == sum of edges
        REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(mgs->rootsSelected() == 4);
        CHECK(run.reportedCost <= 2.0 * *gridDijkstra(grid, start, goal, moves) + 1e-9);
        // The pocket sub-graphs are still there, never merged (their states are not on the path).
        CHECK(mgs->search()->subgraph(2).active());
        CHECK(mgs->search()->subgraph(3).active());
        for (const auto& s : run.states)
            CHECK_FALSE((s[0] < 4.5 && s[1] < 3.5));
    }
}

TEST_CASE("MGS h_connect keys are re-evaluated lazily on pop", "[mgs]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    std::size_t expansionsWith = 0, expansionsWithout = 0;
    for (bool refresh : {true, false})
    {
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 10.0, 3);
        mgs->setConnectRadius(1.0);
        mgs->setRefreshKeys(refresh);
        REQUIRE(solveAndCheck(*mgs, problem, moves).status == ob::PlannerStatus::EXACT_SOLUTION);
        const auto& st = mgs->search()->stats();
        if (refresh)
        {
            CHECK(st.keyRefreshes > 0);
            CHECK(st.keysRaised <= st.keyRefreshes);
            expansionsWith = st.expansions;
        }
        else
        {
            CHECK(st.keyRefreshes == 0);
            expansionsWithout = st.expansions;
        }
    }
    CHECK(expansionsWith > 0);
    CHECK(expansionsWithout > 0);
}

TEST_CASE("MGS looks at the termination condition inside merges and starts over after one stopped there",
          "[mgs]")
{
    // A cup around the start: the anchor fills it while the root's graph grows outside, so merges hand on
    // hundreds of states. The condition fires at its k-th look, for k across the whole search.
    std::vector<std::string> rows(80, std::string(120, '.'));
    for (int x = 20; x <= 60; ++x)
        rows[60][x] = '#';
    for (int y = 20; y <= 60; ++y)
        rows[y][20] = rows[y][60] = '#';
    rows[40][40] = 'S';
    rows[70][110] = 'G';
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(rows, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const GridProblem problem = makeProblem(grid, start, goal);

    auto reference = makeGridMgs(problem, moves, 3.0, 3);
    reference->setRoots("40,10");
    std::size_t looks = 0;
    REQUIRE(reference->solve(ob::PlannerTerminationCondition([&looks] { return ++looks == 0; })) ==
            ob::PlannerStatus::EXACT_SOLUTION);
    const MgsRun expected = solveAndCheck(*reference, problem, moves);
    REQUIRE(reference->search()->stats().merges > 0);
    INFO("looks " << looks << ", merges " << reference->search()->stats().merges << ", expansions "
                  << reference->search()->stats().expansions);

    std::size_t interrupted = 0;
    for (std::size_t k = 1; k < looks; k += std::max<std::size_t>(1, looks / 400))
    {
        problem.pdef->clearSolutionPaths();
        auto mgs = makeGridMgs(problem, moves, 3.0, 3);
        mgs->setRoots("40,10");
        std::size_t calls = 0;
        const ob::PlannerStatus status =
            mgs->solve(ob::PlannerTerminationCondition([&] { return ++calls >= k; }));
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        REQUIRE(status == ob::PlannerStatus::TIMEOUT);
        if (!mgs->search()->interrupted())
            continue;
        ++interrupted;
        // The next solve() is a new search, the same as a first one: the same path.
        const MgsRun again = solveAndCheck(*mgs, problem, moves);
        REQUIRE(again.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(again.states == expected.states);
    }
    CHECK(interrupted > 0);
}

TEST_CASE("MGS orders OPEN by a user heuristic (heuristic 'user')", "[mgs][heuristic]")
{
    Cell start, goal;
    const auto grid = OccupancyGrid::fromAscii(WALL_MAP, &start, &goal);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const double optimal = *gridDijkstra(grid, start, goal, moves);
    for (unsigned int m : {1u, 2u})
    {
        INFO("m = " << m);
        const GridProblem problem = makeProblem(grid, start, goal);
        auto mgs = makeGridMgs(problem, moves, 1.0, m);
        // h = 0 is admissible: with epsilon 1 the cost is at most the lattice optimum (connections are
        // straight edges, which can undercut it), and the function must be what is used.
        std::size_t calls = 0;
        mgs->setHeuristic(
            [&calls](const ob::State*)
            {
                ++calls;
                return 0.0;
            });
        CHECK(mgs->getHeuristicName() == "user");
        mgs->setup();
        const MgsRun run = solveAndCheck(*mgs, problem, moves);
        REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(calls > 0);
        CHECK(run.reportedCost <= optimal + 1e-9);
        // With h = 0 the anchor is uniform-cost search: it expands more than with the joint distance.
        const GridProblem again = makeProblem(grid, start, goal);
        auto joint = makeGridMgs(again, moves, 1.0, m);
        const MgsRun guided = solveAndCheck(*joint, again, moves);
        REQUIRE(guided.status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(guided.reportedCost <= optimal + 1e-9);
        CHECK(run.expansions > guided.expansions);
    }
}
