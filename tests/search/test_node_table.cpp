// NodeTable hashing of integer coordinates, SearchRecords and path reconstruction, LatticeGraph expansion.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/SearchRecords.h>
#include <ompl_mgs/search/detail/NodeTable.h>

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

TEST_CASE("LatticeGraph visits valid successors, checking each new state once and no motion",
          "[search][graph]")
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
    CHECK(graph.valid(start));
    CHECK(graph.valid(goal));

    const ob::PlannerTerminationCondition never([] { return false; });
    std::vector<std::pair<std::vector<double>, double>> visited;
    auto collect = [&](NodeId v, double cost, SuccessorKind kind)
    {
        CHECK(kind == SuccessorKind::Primitive);
        const double* x = graph.nodes().values(v);
        visited.push_back({{x[0], x[1]}, cost});
    };
    CHECK(graph.forEachSuccessor(start, never, GoalConnections::All, collect));
    // 8 neighbours of (1,1) minus the blocked (2,1): seven valid successors, the goal (2,2) among them.
    REQUIRE(visited.size() == 7);
    bool sawGoal = false;
    for (const auto& [x, cost] : visited)
    {
        const bool diagonal = x[0] != 1.0 && x[1] != 1.0;
        CHECK(cost == Approx(diagonal ? std::sqrt(2.0) : 1.0));
        CHECK_FALSE((x[0] == 2.0 && x[1] == 1.0));
        sawGoal = sawGoal || (x[0] == 2.0 && x[1] == 2.0);
    }
    CHECK(sawGoal);
    CHECK(graph.motionChecks() == 0);
    CHECK(graph.stateChecks() == 7);   // seven new lattice points; the goal was known
    CHECK(graph.nodes().size() == 9);  // start, goal, six new valid ones and the blocked cell
    CHECK(graph.invalidNodes() == 1);
    CHECK(graph.generated() == 6);

    // A second visit finds every node (no state checked again).
    visited.clear();
    CHECK(graph.forEachSuccessor(start, never, GoalConnections::All, collect));
    CHECK(visited.size() == 7);
    CHECK(graph.stateChecks() == 7);

    // A stopped termination condition interrupts the visit.
    const ob::PlannerTerminationCondition always([] { return true; });
    CHECK_FALSE(
        graph.forEachSuccessor(start, always, GoalConnections::All, [](NodeId, double, SuccessorKind) {}));
    problem.si->freeState(goalState);
}

TEST_CASE("LatticeGraph: off-lattice nodes step onto the lattice; goal connections by kind",
          "[search][graph]")
{
    const OccupancyGrid open(2, 6, 6);
    const auto problem = makeGridProblem(open, {1, 1, 0}, {4, 4, 0});
    auto lattice = std::make_shared<Lattice>(problem.si);
    lattice->setSteps({1.0});
    LatticeGraphOptions options;
    options.goalThreshold = 2.0;
    LatticeGraph graph(
        lattice, PrimitiveSet(*lattice, gridPrimitives(GridConnectivity::Four, true), EdgeCostKind::Length),
        options);
    const NodeId start = graph.reset(problem.pdef->getStartState(0));
    // An off-lattice goal half a cell from the lattice point (3, 2).
    ob::State* off = problem.si->allocState();
    double* v = off->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = 3.0;
    v[1] = 2.5;
    const NodeId goal = graph.addGoal(off);
    CHECK_FALSE(graph.nodes().onLattice(goal));
    // The goal state as a root (MGS's goal roots) is the goal node itself, taken as valid.
    CHECK(graph.nodeForState(off) == goal);
    CHECK(graph.stateChecks() == 0);
    // An off-lattice state that is no goal: its own node, checked now.
    ob::State* other = problem.si->allocState();
    other->as<ob::RealVectorStateSpace::StateType>()->values[0] = 3.0;
    other->as<ob::RealVectorStateSpace::StateType>()->values[1] = 2.4;
    const NodeId root = graph.nodeForState(other);
    problem.si->freeState(other);
    CHECK(root != goal);
    CHECK_FALSE(graph.isGoalNode(root));
    CHECK(graph.valid(root));
    CHECK(graph.stateChecks() == 1);
    const ob::PlannerTerminationCondition never([] { return false; });

    std::vector<std::pair<SuccessorKind, double>> kinds;
    auto collect = [&](NodeId, double cost, SuccessorKind kind)
    {
        kinds.push_back({kind, cost});
    };
    CHECK(graph.forEachSuccessor(root, never, GoalConnections::None, collect));
    // First the step onto its nearest lattice point, then the four moves, priced by length.
    REQUIRE(kinds.size() == 5);
    CHECK(kinds[0].first == SuccessorKind::LatticeStep);
    CHECK(kinds[0].second == Approx(0.4));
    for (std::size_t i = 1; i < kinds.size(); ++i)
        CHECK(kinds[i].first == SuccessorKind::Primitive);

    // From the start (distance to the goal 2.06 > 2) no connection; from (2, 2) (distance 1.12) one.
    kinds.clear();
    CHECK(graph.forEachSuccessor(start, never, GoalConnections::All, collect));
    CHECK(kinds.size() == 4);
    ob::State* at22 = cellState(problem.si, {2, 2, 0});
    const NodeId near = graph.nodeForState(at22);  // a lattice point: its lattice node
    CHECK(graph.nodes().onLattice(near));
    CHECK(graph.nodeForState(at22) == near);
    problem.si->freeState(at22);
    kinds.clear();
    CHECK(graph.forEachSuccessor(near, never, GoalConnections::None, collect));
    CHECK(kinds.size() == 4);
    kinds.clear();
    CHECK(graph.forEachSuccessor(near, never, GoalConnections::OffLattice, collect));
    REQUIRE(kinds.size() == 5);
    CHECK(kinds.back().first == SuccessorKind::GoalConnection);
    CHECK(kinds.back().second == Approx(std::hypot(1.0, 0.5)));
    CHECK(graph.motionChecks() == 0);
    CHECK(graph.checkMotion(near, goal));
    CHECK(graph.motionChecks() == 1);
    problem.si->freeState(off);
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

namespace
{
    /// Every state's end effector at the same point: every node is within any snap distance of the goal.
    class ConstantPosition : public TaskSpaceProvider
    {
      public:
        void endEffectorPosition(const ob::State*, double xyz[3]) const override
        {
            xyz[0] = xyz[1] = xyz[2] = 0.0;
        }
    };
}  // namespace

TEST_CASE("LatticeGraph snaps to a goal whose end effector is near, however far in joint space",
          "[search][graph]")
{
    const OccupancyGrid open(2, 12, 12);
    const auto problem = makeGridProblem(open, {1, 1, 0}, {10, 10, 0});
    for (double snap : {0.0, 0.05})
    {
        auto lattice = std::make_shared<Lattice>(problem.si);
        lattice->setSteps({1.0});
        LatticeGraphOptions options;
        options.goalThreshold = 1.5;
        options.taskSpace = std::make_shared<ConstantPosition>();
        options.snapDistance = snap;
        LatticeGraph graph(
            lattice,
            PrimitiveSet(*lattice, gridPrimitives(GridConnectivity::Four, true), EdgeCostKind::Length),
            options);
        const NodeId start = graph.reset(problem.pdef->getStartState(0));
        ob::State* goalState = cellState(problem.si, {10, 10, 0});
        const NodeId goal = graph.addGoal(goalState);
        problem.si->freeState(goalState);
        bool connected = false;
        double cost = 0.0;
        CHECK(graph.forEachSuccessor(start, ob::PlannerTerminationCondition([] { return false; }),
                                     GoalConnections::All,
                                     [&](NodeId v, double c, SuccessorKind kind)
                                     {
                                         if (kind == SuccessorKind::GoalConnection && v == goal)
                                         {
                                             connected = true;
                                             cost = c;
                                         }
                                     }));
        INFO("snap " << snap);
        CHECK(connected == (snap > 0.0));  // 12.7 cells away: beyond the joint-space threshold of 1.5
        if (connected)
            CHECK(cost == Approx(std::hypot(9.0, 9.0)));
    }
}
