// FOCAL's heuristic in MGS's anchor (parameter focal_heuristic): every choice keeps Theorem 1's bound, the
// summed heuristic adds its parts as documented, and a bad name is an error naming the parameter. The plateau
// case shows why the default adds joint distance: a "hand" that sees only x ties every state of a column.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/Heuristic.h>

#include "MgsGridHarness.h"
#include "support/InputErrorOf.h"

namespace ob = ompl::base;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    /// An end effector at the grid cell itself (task distance = joint distance), or at its x alone.
    struct CellProvider : TaskSpaceProvider
    {
        bool xOnly{false};
        void endEffectorPosition(const ob::State* s, double xyz[3]) const override
        {
            const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            xyz[0] = v[0];
            xyz[1] = xOnly ? 0.0 : v[1];
            xyz[2] = 0.0;
        }
    };

    struct Constant : Heuristic
    {
        double value;
        explicit Constant(double v) : value(v) {}
        double estimate(const ob::State*, const double*) const override { return value; }
    };

    MgsRun solveWith(const OccupancyGrid& grid, const Cell& start, const Cell& goal, const std::string& focal,
                     bool xOnly, double epsilon)
    {
        const auto moves = gridPrimitives(GridConnectivity::Eight, true);
        const GridProblem problem = makeProblem(grid, start, goal);
        MGS mgs(problem.si);
        configureGridMgs(mgs, moves, epsilon, 1);  // the anchor alone: FOCAL's order is all that differs
        auto provider = std::make_shared<CellProvider>();
        provider->xOnly = xOnly;
        mgs.setTaskSpaceProvider(provider);
        mgs.params().setParam("focal_heuristic", focal);
        mgs.setProblemDefinition(problem.pdef);
        mgs.setup();
        return solveAndCheck(mgs, problem, moves);
    }
}  // namespace

TEST_CASE("WeightedSumHeuristic is a + weight x b", "[mgs][heuristic]")
{
    const WeightedSumHeuristic sum(std::make_unique<Constant>(2.0), std::make_unique<Constant>(0.5), 3.0);
    CHECK(sum.estimate(nullptr, nullptr) == 3.5);
}

TEST_CASE("Every focal_heuristic keeps MGS within epsilon of the optimum", "[mgs][heuristic]")
{
    quietOmplLogs();
    const auto moves = gridPrimitives(GridConnectivity::Eight, true);
    for (unsigned seed : {3u, 11u, 29u})
    {
        auto grid = OccupancyGrid::random(2, 24, 24, 1, 0.3, seed);
        const Cell start{0, 0, 0}, goal{23, 23, 0};
        grid.setBlocked(start, false);
        grid.setBlocked(goal, false);
        const auto optimum = gridDijkstra(grid, start, goal, moves);
        for (const std::string focal : {"task", "joint", "task_joint"})
            for (bool xOnly : {false, true})
            {
                INFO("seed " << seed << ", focal_heuristic " << focal << ", x only " << xOnly);
                const MgsRun run = solveWith(grid, start, goal, focal, xOnly, 2.0);
                if (!optimum)
                {
                    CHECK(run.status == ob::PlannerStatus::ABORT);
                    continue;
                }
                REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
                CHECK(run.reportedCost <= 2.0 * *optimum + 1e-9);
            }
    }
}

TEST_CASE("On a task-space plateau the summed focal heuristic expands fewer states", "[mgs][heuristic]")
{
    // An open 40 x 40 grid, the goal in the far corner, a hand that sees only x: once x is right, "task"
    // ties every state of the goal's column and FOCAL has nothing to go by, while "task_joint" still points
    // at the goal. The bound is loose, so FOCAL holds nearly all of OPEN.
    quietOmplLogs();
    OccupancyGrid grid(2, 40, 40);
    const Cell start{0, 0, 0}, goal{39, 39, 0};
    const MgsRun task = solveWith(grid, start, goal, "task", true, 50.0);
    const MgsRun summed = solveWith(grid, start, goal, "task_joint", true, 50.0);
    REQUIRE(task.status == ob::PlannerStatus::EXACT_SOLUTION);
    REQUIRE(summed.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(summed.expansions < task.expansions);
}

TEST_CASE("An unknown focal_heuristic is an error naming the parameter", "[mgs][heuristic]")
{
    const GridProblem problem = makeProblem(OccupancyGrid(2, 4, 4), {0, 0, 0}, {3, 3, 0});
    MGS mgs(problem.si);
    CHECK(mgs.getFocalHeuristic() == "task_joint");
    const std::string message = inputErrorOf([&] { mgs.setFocalHeuristic("euclid"); });
    CHECK_THAT(message, Catch::Contains("focal_heuristic") && Catch::Contains("euclid") &&
                            Catch::Contains("task_joint"));
    CHECK(mgs.getFocalHeuristic() == "task_joint");
}
