// MHAStar (shared MHA*) on occupancy grids against an exact Dijkstra: the w1 * w2 bound and completeness hold
// whatever the inadmissible heuristics say, also when they point the wrong way.

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/MHAStar.h>
#include <ompl_mgs/planners/WAStar.h>
#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/WorkspaceDistance.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "support/GridProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    /// End-effector position of a grid state: the cell itself (z = 0), one metre per cell.
    class CellPosition : public TaskSpaceProvider
    {
      public:
        void endEffectorPosition(const ob::State* s, double xyz[3]) const override
        {
            const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            xyz[0] = v[0];
            xyz[1] = v[1];
            xyz[2] = 0.0;
        }
    };

    /// A workspace distance that measures to a decoy point, not the goal: a misleading inadmissible
    /// heuristic.
    class DecoyDistance : public WorkspaceDistance
    {
      public:
        explicit DecoyDistance(std::array<double, 3> decoy) : decoy_(decoy) {}
        void prepare(const std::vector<std::array<double, 3>>&) override { ++prepared; }
        double distance(const double xyz[3]) const override
        {
            return std::hypot(xyz[0] - decoy_[0], xyz[1] - decoy_[1]);
        }
        double cellSize() const override { return 1.0; }
        int prepared = 0;

      private:
        std::array<double, 3> decoy_;
    };

    struct Outcome
    {
        ob::PlannerStatus status;
        double cost = 0.0;
        std::uint64_t expansions = 0;
        std::vector<std::vector<double>> states;
    };

    Outcome run(BestFirstPlanner& planner, const GridProblem& problem)
    {
        planner.setProblemDefinition(problem.pdef);
        planner.setup();
        Outcome out;
        out.status = planner.solve(20.0);
        out.expansions = planner.expansions();
        if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            auto path = problem.pdef->getSolutionPath()->as<og::PathGeometric>();
            CHECK(path->check());
            out.cost = path->length();
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                std::vector<double> v;
                problem.si->getStateSpace()->copyToReals(v, path->getState(i));
                out.states.push_back(v);
            }
        }
        return out;
    }

    void configure(LatticePlannerBase& planner, const std::vector<MotionPrimitive>& moves)
    {
        planner.setResolution("1");
        planner.setPrimitives(moves);
        planner.setGoalThreshold(0.0);
        planner.setTaskSpaceProvider(std::make_shared<CellPosition>());
    }
}  // namespace

TEST_CASE("MHAStar stays within w1 * w2 of the optimum and is complete, even with misleading heuristics",
          "[planners][mha]")
{
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    quietOmplLogs();
    int solved = 0, unsolvable = 0;
    for (std::uint32_t seed = 1; seed <= 30; ++seed)
    {
        auto grid = OccupancyGrid::random(2, 20, 16, 1, 0.25 + 0.1 * (seed % 3), seed);
        const Cell s{0, 0, 0}, g{19, 15, 0};
        grid.setBlocked(s, false);
        grid.setBlocked(g, false);
        const auto optimum = gridDijkstra(grid, s, g, moves);
        for (const auto& [w1, w2] : {std::pair{1.0, 1.0}, std::pair{2.0, 1.5}, std::pair{10.0, 5.0}})
            for (bool lazyStates : {false, true})
            {
                INFO("seed " << seed << " w1 " << w1 << " w2 " << w2 << " lazy states " << lazyStates);
                const auto problem = makeGridProblem(grid, s, g);
                MHAStar planner(problem.si);
                configure(planner, moves);
                planner.setWeight(w1);
                planner.setAnchorWeight(w2);
                planner.setLazyStates(lazyStates);
                // The "bfs" queue is drawn to the far corner away from the goal, the "task" queue to the
                // goal.
                auto decoy = std::make_shared<DecoyDistance>(std::array<double, 3>{0.0, 15.0, 0.0});
                planner.setWorkspaceDistance(decoy);
                const Outcome out = run(planner, problem);
                CHECK(decoy->prepared == 1);  // prepared once for the query
                if (!optimum)
                {
                    CHECK(out.status == ob::PlannerStatus::ABORT);
                    ++unsolvable;
                    continue;
                }
                REQUIRE(out.status == ob::PlannerStatus::EXACT_SOLUTION);
                ++solved;
                CHECK(out.cost <= w1 * w2 * *optimum + 1e-9);
                CHECK(out.cost >= *optimum - 1e-9);
                if (w1 == 1.0 && w2 == 1.0)
                    CHECK(out.cost == Approx(*optimum).epsilon(1e-12));
            }
    }
    CHECK(solved > 60);
    CHECK(unsolvable > 0);
}

TEST_CASE("MHAStar: a good inadmissible heuristic expands less than the anchor alone", "[planners][mha]")
{
    quietOmplLogs();
    // An open grid: the anchor (joint distance, w1 = 1 here) expands a wide front; the task queue goes
    // straight. Same problem, same bound.
    OccupancyGrid open(2, 40, 40);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    const auto problem = makeGridProblem(open, {0, 0, 0}, {39, 30, 0});
    MHAStar mha(problem.si);
    configure(mha, moves);
    mha.setWeight(1.0);
    mha.setAnchorWeight(3.0);
    mha.setHeuristics("task");
    const Outcome guided = run(mha, problem);
    REQUIRE(guided.status == ob::PlannerStatus::EXACT_SOLUTION);

    const auto again = makeGridProblem(open, {0, 0, 0}, {39, 30, 0});
    WAStar astar(again.si);
    configure(astar, moves);
    astar.setWeight(1.0);
    const Outcome plain = run(astar, again);
    REQUIRE(plain.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(guided.cost <= 3.0 * plain.cost + 1e-9);
    CHECK(guided.expansions <= plain.expansions);
}

TEST_CASE("MHAStar is deterministic and its parameters are checked", "[planners][mha]")
{
    quietOmplLogs();
    auto grid = OccupancyGrid::random(2, 20, 16, 1, 0.3, 7);
    const Cell s{0, 0, 0}, g{19, 15, 0};
    grid.setBlocked(s, false);
    grid.setBlocked(g, false);
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    std::vector<std::vector<double>> reference;
    for (int i = 0; i < 2; ++i)
    {
        const auto problem = makeGridProblem(grid, s, g);
        MHAStar planner(problem.si);
        configure(planner, moves);
        planner.setWorkspaceDistance(std::make_shared<DecoyDistance>(std::array<double, 3>{19.0, 0.0, 0.0}));
        const Outcome out = run(planner, problem);
        REQUIRE(out.status == ob::PlannerStatus::EXACT_SOLUTION);
        if (i == 0)
            reference = out.states;
        else
            CHECK(out.states == reference);
    }
    const auto problem = makeGridProblem(grid, s, g);
    MHAStar planner(problem.si);
    CHECK(planner.getHeuristics() == "bfs_joint,task_joint");
    CHECK(planner.getWeight() * planner.getAnchorWeight() == 50.0);
    CHECK_THROWS_AS(planner.setWeight(0.5), InputError);
    CHECK_THROWS_AS(planner.setAnchorWeight(std::nan("")), InputError);
    CHECK_THROWS_AS(planner.setHeuristics("bfs,nonsense"), InputError);
    CHECK_THROWS_AS(planner.setHeuristics(""), InputError);
    CHECK(planner.params().setParam("heuristics", "task"));
    CHECK(planner.getHeuristics() == "task");
    CHECK(planner.params().setParam("heuristics", "task_joint, bfs"));
    CHECK(planner.getHeuristics() == "task_joint,bfs");
}
