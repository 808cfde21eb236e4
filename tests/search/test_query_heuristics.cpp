// QueryHeuristics: how many FOCAL orders a focal_heuristic list gives, with and without a mobile base's
// clearance floor ("joint_clear" is "joint" without one, and a list naming both then orders FOCAL once) and
// without a task space (the end-effector orders are then the joint distance as well), and what "auto" is.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/QueryHeuristics.h>
#include <ompl_mgs/search/WorkspaceDistance.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/GridProblem.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    /// A floor distance that counts how often it is prepared.
    struct CountingFloor : PlanarBaseDistance
    {
        int prepared{0};
        double gx{0.0}, gy{0.0};
        void prepare(double x, double y) override
        {
            ++prepared;
            gx = x;
            gy = y;
        }
        double distance(double x, double y) const override { return std::hypot(x - gx, y - gy); }
    };
    /// A workspace distance: the straight distance to the prepared goal (no obstacles).
    struct StraightWorkspace : WorkspaceDistance
    {
        std::array<double, 3> goal{};
        void prepare(const std::vector<std::array<double, 3>>& goals) override { goal = goals.front(); }
        double distance(const double xyz[3]) const override
        {
            return std::hypot(xyz[0] - goal[0], xyz[1] - goal[1]);
        }
        double cellSize() const override { return 1.0; }
    };
}  // namespace

TEST_CASE("QueryHeuristics: joint_clear orders FOCAL only with a clearance floor and exact goals",
          "[search][heuristic]")
{
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S..", "...", "..G"}, &s, &g);
    const auto problem = makeGridProblem(grid, s, g);
    auto lattice = std::make_shared<Lattice>(problem.si);
    lattice->setSteps({1.0});
    LatticeGraphOptions options;
    options.goalThreshold = 0.0;
    LatticeGraph graph(
        lattice, PrimitiveSet(*lattice, gridPrimitives(GridConnectivity::Eight, true), EdgeCostKind::Length),
        options);
    graph.reset(problem.pdef->getStartState(0));
    ob::State* goalState = cellState(problem.si, g);
    graph.addGoal(goalState);

    const auto orders = [&](const std::string& focal, bool withBase, bool withClear, bool exactGoals,
                            int* clearPrepared = nullptr)
    {
        HeuristicChoice choice;
        choice.admissible = "joint";
        choice.focal = focal;
        auto floor = std::make_shared<CountingFloor>(), clear = std::make_shared<CountingFloor>();
        if (withBase)
        {
            choice.base = floor;
            choice.baseDims = PlanarBaseDims{0, 1};
            if (withClear)
                choice.baseClear = clear;
        }
        QueryHeuristics heuristics(graph, choice, nullptr, exactGoals);
        if (clearPrepared)
            *clearPrepared = clear->prepared;
        return heuristics.focalCount();
    };
    // An arm (no base): the list is "joint" once, whichever order it names them in.
    CHECK(orders("joint,joint_clear", false, false, true) == 1);
    CHECK(orders("joint_clear,joint", false, false, true) == 1);
    CHECK(orders("joint_clear", false, false, true) == 1);
    CHECK(orders("task,joint_clear", false, false, true) == 2);  // nothing to fold it into
    // No task space (this grid has none): the end-effector orders are the joint distance, folded into
    // "joint".
    CHECK(orders("joint,joint_clear,bfs_joint", false, false, true) == 1);
    CHECK(orders("joint,task,task_joint,bfs", false, false, true) == 1);
    CHECK(orders("bfs_joint", false, false, true) == 1);
    // "auto": without a task space "joint" (one order); with a base and its clearance floor the mobile list,
    // whose end-effector orders fold away here (no task space): joint and joint_clear.
    CHECK(orders("auto", false, false, true) == 1);
    CHECK(orders("auto", true, true, true) == 2);
    // Goal regions: no clearance order either.
    CHECK(orders("auto", true, true, false) == 1);

    // "auto" for an arm with a task space and a workspace distance: the BFS distance alone when a search also
    // grows from the goal, with the joint distance when none does; a mobile base keeps its list.
    const auto autoNames = [&](bool goalSearch, bool withBase, bool exactGoals)
    {
        HeuristicChoice choice;
        choice.admissible = "joint";
        choice.focal = "auto";
        choice.taskSpace = std::make_shared<GridPointProvider>();
        choice.workspace = std::make_shared<StraightWorkspace>();
        choice.goalSearch = goalSearch;
        if (withBase)
        {
            choice.base = std::make_shared<CountingFloor>();
            choice.baseClear = std::make_shared<CountingFloor>();
            choice.baseDims = PlanarBaseDims{0, 1};
        }
        return QueryHeuristics(graph, choice, nullptr, exactGoals).focalNames();
    };
    using Names = std::vector<std::string>;
    CHECK(autoNames(true, false, true) == Names{"bfs"});
    CHECK(autoNames(false, false, true) == Names{"bfs_joint"});
    CHECK(autoNames(true, true, true) == Names{"joint", "joint_clear", "bfs", "bfs_joint"});
    CHECK(autoNames(false, true, true) == Names{"joint", "joint_clear", "bfs", "bfs_joint"});
    // Goal regions on a base: no clearance floor and bfs_joint is bfs.
    CHECK(autoNames(true, true, false) == Names{"joint", "bfs"});
    // A base without a clearance floor: the same.
    CHECK(orders("joint,joint_clear", true, false, true) == 1);
    // With one: two orders, and the clearance floor is prepared for the query's goal.
    int prepared = 0;
    CHECK(orders("joint,joint_clear", true, true, true, &prepared) == 2);
    CHECK(prepared == 1);
    CHECK(orders("joint", true, true, true, &prepared) == 1);
    CHECK(prepared == 0);  // not asked for: not prepared
    // Goal regions have no joint terms: the clearance floor is neither prepared nor a second order.
    CHECK(orders("joint,joint_clear", true, true, false, &prepared) == 1);
    CHECK(prepared == 0);
    problem.si->freeState(goalState);
}
