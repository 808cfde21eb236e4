// NodeTable hashing of integer coordinates, SearchRecords and path reconstruction, LatticeGraph expansion.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/NodeTable.h>
#include <ompl_mgs/search/SearchRecords.h>

#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "support/GridProblem.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

TEST_CASE("NodeTable finds every inserted coordinate and nothing else", "[search][nodes]")
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-1000, 1000);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setup();
    NodeTable table(si, 3);
    ob::State* s = si->allocState();
    std::mt19937 rng(7);
    std::set<std::array<int, 3>> inserted;
    std::vector<std::array<int, 3>> order;
    while (inserted.size() < 20000)
    {
        std::array<int, 3> c{int(rng() % 101) - 50, int(rng() % 101) - 50, int(rng() % 5) - 2};
        if (!inserted.insert(c).second)
        {
            CHECK(table.find(c.data()) != INVALID_NODE);
            continue;
        }
        const double v[3] = {double(c[0]), double(c[1]), double(c[2])};
        REQUIRE(table.find(c.data()) == INVALID_NODE);
        const NodeId id = table.addLatticeNode(c.data(), v, s);
        CHECK(id == order.size());
        order.push_back(c);
    }
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        REQUIRE(table.find(order[i].data()) == i);
        CHECK(table.coords(NodeId(i))[0] == order[i][0]);
        CHECK(table.values(NodeId(i))[2] == double(order[i][2]));
    }
    // An off-lattice node is stored but never found by coordinates.
    const std::array<int, 3> far{500, 500, 500};
    const double fv[3] = {500.2, 500, 500};
    const NodeId off = table.addOffLatticeNode(far.data(), fv, s);
    CHECK_FALSE(table.onLattice(off));
    CHECK(table.find(far.data()) == INVALID_NODE);
    table.clear();
    CHECK(table.size() == 0);
    CHECK(table.find(order[0].data()) == INVALID_NODE);
    si->freeState(s);
}

TEST_CASE("reconstructPath follows parents from the root", "[search][records]")
{
    SearchRecords r;
    r.ensure(5);
    r.reach(3, 0.0, INVALID_NODE);
    r.reach(1, 1.0, 3);
    r.reach(4, 2.0, 1);
    CHECK(reconstructPath(r, 4) == std::vector<NodeId>{3, 1, 4});
    CHECK(r.status(0) == NodeStatus::Unseen);
    CHECK(r.g(100) == std::numeric_limits<double>::infinity());
    r.setParent(3, 4);  // a cycle is a bug, reported rather than looped on
    CHECK_THROWS_AS(reconstructPath(r, 4), std::logic_error);
}

TEST_CASE("LatticeGraph generates valid successors and checks motions only when asked", "[search][graph]")
{
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"...", ".S#", "..G"}, &s, &g);
    const auto problem = makeGridProblem(grid, s, g);
    auto lattice = std::make_shared<Lattice>(problem.si);
    lattice->setSteps({1.0});
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    LatticeGraphOptions options;
    options.goalThreshold = 0.0;
    LatticeGraph graph(lattice, PrimitiveSet(*lattice, moves, EdgeCostKind::Length), options);
    const NodeId start = graph.reset(problem.pdef->getStartState(0));
    ob::State* goalState = cellState(problem.si, g);
    const NodeId goal = graph.addGoal(goalState);
    CHECK(graph.nodes().onLattice(goal));
    CHECK(graph.isGoalNode(goal));

    // Nothing wanted: no motion checked, nothing created.
    const ob::PlannerTerminationCondition never([] { return false; });
    CHECK(graph.expand(
        start, never, [](NodeId, double) { return false; }, [](NodeId, double) {}));
    CHECK(graph.motionChecks() == 0);
    CHECK(graph.nodes().size() == 2);

    std::vector<std::pair<std::vector<double>, double>> taken;
    CHECK(graph.expand(
        start, never, [](NodeId, double) { return true; },
        [&](NodeId v, double cost)
        {
            const double* x = graph.nodes().values(v);
            taken.push_back({{x[0], x[1]}, cost});
        }));
    CHECK(graph.motionChecks() == 8);
    // 8 neighbours of (1,1) minus the blocked (2,1): seven valid edges, the goal (2,2) among them.
    REQUIRE(taken.size() == 7);
    bool sawGoal = false;
    for (const auto& [x, cost] : taken)
    {
        const bool diagonal = x[0] != 1.0 && x[1] != 1.0;
        CHECK(cost == Approx(diagonal ? std::sqrt(2.0) : 1.0));
        CHECK_FALSE((x[0] == 2.0 && x[1] == 1.0));
        sawGoal = sawGoal || (x[0] == 2.0 && x[1] == 2.0);
    }
    CHECK(sawGoal);
    CHECK(graph.nodes().size() == 8);  // start, goal (existing), six new

    // A stopped termination condition interrupts the expansion.
    const ob::PlannerTerminationCondition always([] { return true; });
    CHECK_FALSE(graph.expand(
        start, always, [](NodeId, double) { return true; }, [](NodeId, double) {}));
    problem.si->freeState(goalState);
}

TEST_CASE("grid support: Dijkstra on hand-made maps", "[support]")
{
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S.#", "..#", "#.G"}, &s, &g);
    CHECK(gridDijkstra(grid, s, g, gridPrimitives(GridConnectivity::Four, true)).value() == 4.0);
    CHECK(gridDijkstra(grid, s, g, gridPrimitives(GridConnectivity::Eight, true)).value() ==
          Approx(2.0 * std::sqrt(2.0)));
    CHECK(gridDijkstra(grid, s, g, gridPrimitives(GridConnectivity::Eight, false)).value() == 2.0);
    const auto walled = OccupancyGrid::fromAscii({"S#.", ".#.", ".#G"}, &s, &g);
    CHECK_FALSE(gridDijkstra(walled, s, g, gridPrimitives(GridConnectivity::Eight, true)).has_value());
    OccupancyGrid cube(3, 3, 3, 3);
    CHECK(
        gridDijkstra(cube, {0, 0, 0}, {2, 2, 2}, gridPrimitives(GridConnectivity::TwentySix, true)).value() ==
        Approx(2.0 * std::sqrt(3.0)));
    CHECK(gridDijkstra(cube, {0, 0, 0}, {2, 2, 2}, gridPrimitives(GridConnectivity::Six, true)).value() ==
          6.0);
    CHECK(gridPrimitives(GridConnectivity::TwentySix, true).size() == 26);
    CHECK(gridPrimitives(GridConnectivity::Four, true).size() == 4);
    // Same seed, same grid; the checker rounds states to cells.
    const auto a = OccupancyGrid::random(2, 10, 10, 1, 0.4, 9);
    const auto b = OccupancyGrid::random(2, 10, 10, 1, 0.4, 9);
    int blocked = 0;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
        {
            CHECK(a.isFree({x, y, 0}) == b.isFree({x, y, 0}));
            blocked += a.isFree({x, y, 0}) ? 0 : 1;
        }
    CHECK(blocked > 20);
    CHECK(blocked < 60);
    const auto problem = makeGridProblem(grid, {0, 0, 0}, {2, 2, 0});
    ob::State* st = problem.si->allocState();
    auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = 1.4;
    v[1] = 0.6;
    CHECK(problem.si->isValid(st));  // cell (1, 1)
    v[0] = 1.6;
    CHECK_FALSE(problem.si->isValid(st));  // cell (2, 1)
    problem.si->freeState(st);
}
