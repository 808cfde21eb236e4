// FOCAL's heuristic in MGS's anchor (parameter focal_heuristic): the values makeFocalHeuristic orders by
// (exact, on a plane), every choice keeps Theorem 1's bound in MGS, and a bad name is an error naming the
// parameter. The plateau case shows why the default adds joint distance: a "hand" that sees only x ties every
// state of a column.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/FocalHeuristic.h>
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

    /// A floor distance: the straight distance to the prepared goal with x and y scaled.
    struct ScaledFloor : PlanarBaseDistance
    {
        double fx, fy, gx{0.0}, gy{0.0};
        ScaledFloor(double x, double y) : fx(x), fy(y) {}
        void prepare(double x, double y) override
        {
            gx = x;
            gy = y;
        }
        double distance(double x, double y) const override
        {
            return std::hypot(fx * (x - gx), fy * (y - gy));
        }
    };

    MgsRun solveWith(const OccupancyGrid& grid, const Cell& start, const Cell& goal, const std::string& focal,
                     bool xOnly, double epsilon, std::shared_ptr<PlanarBaseDistance> floor = nullptr,
                     std::shared_ptr<PlanarBaseDistance> clearFloor = nullptr)
    {
        const auto moves = gridPrimitives(GridConnectivity::Eight, true);
        const GridProblem problem = makeProblem(grid, start, goal);
        MGS mgs(problem.si);
        configureGridMgs(mgs, moves, epsilon, 1);  // the anchor alone: FOCAL's order is all that differs
        auto provider = std::make_shared<CellProvider>();
        provider->xOnly = xOnly;
        mgs.setTaskSpaceProvider(provider);
        mgs.params().setParam("focal_heuristic", focal);
        if (floor)
            mgs.setPlanarBase(floor, PlanarBaseDims{0, 1}, clearFloor);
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

namespace
{
    /// A 2D real-vector space, its lattice and states by coordinates, for makeFocalHeuristic.
    struct Plane
    {
        ob::SpaceInformationPtr si;
        std::unique_ptr<Lattice> lattice;
        std::vector<ob::State*> states;
        std::vector<std::vector<double>> values;

        Plane()
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(-10.0, 10.0);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State*) { return true; });
            si->setup();
            lattice = std::make_unique<Lattice>(si);
        }
        ~Plane()
        {
            for (ob::State* s : states)
                si->freeState(s);
        }
        std::size_t add(double x, double y)
        {
            ob::State* s = si->allocState();
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
            states.push_back(s);
            values.emplace_back(2);
            lattice->readValues(s, values.back().data());
            return states.size() - 1;
        }
        FocalHeuristicQuery query(std::size_t start, std::size_t goal, bool xOnly, double scale = 0.5)
        {
            auto provider = std::make_shared<CellProvider>();
            provider->xOnly = xOnly;
            FocalHeuristicQuery q;
            q.lattice = lattice.get();
            q.scale = scale;
            q.taskSpace = provider;
            q.start = states[start];
            q.startValues = values[start].data();
            q.goalStates = {states[goal]};
            q.goalValues = {values[goal].data()};
            return q;
        }
        double at(const Heuristic& h, std::size_t i) const { return h.estimate(states[i], values[i].data()); }
    };
}  // namespace

TEST_CASE("makeFocalHeuristic: what each focal_heuristic orders FOCAL by", "[mgs][heuristic]")
{
    Plane plane;
    const std::size_t start = plane.add(0.0, 0.0), goal = plane.add(3.0, 4.0), other = plane.add(1.0, -2.0);
    // Joint distance (scale 0.5): start 2.5, other 0.5 x sqrt(4 + 36). The "hand" sees x only: start 3 m,
    // other 2 m.
    const double jointOther = 0.5 * std::sqrt(40.0);
    const FocalHeuristicQuery query = plane.query(start, goal, true);

    SECTION("task_joint: joint distance plus the metres weighted to equal it at the start")
    {
        const auto h = makeFocalHeuristic("task_joint", query);
        REQUIRE(h);
        CHECK(plane.at(*h, start) == Approx(2.0 * 2.5));
        CHECK(plane.at(*h, goal) == 0.0);
        CHECK(plane.at(*h, other) == Approx(jointOther + (2.5 / 3.0) * 2.0));
    }
    SECTION("task: the end-effector distance in metres")
    {
        const auto h = makeFocalHeuristic("task", query);
        REQUIRE(h);
        CHECK(plane.at(*h, start) == Approx(3.0));
        CHECK(plane.at(*h, other) == Approx(2.0));
    }
    SECTION("joint, or nothing to measure the hand by: the admissible heuristic (none returned)")
    {
        CHECK_FALSE(makeFocalHeuristic("joint", query));
        FocalHeuristicQuery noProvider = query;
        noProvider.taskSpace.reset();
        CHECK_FALSE(makeFocalHeuristic("task_joint", noProvider));
        FocalHeuristicQuery noGoals = query;
        noGoals.goalStates.clear();
        noGoals.goalValues.clear();
        CHECK_FALSE(makeFocalHeuristic("task", noGoals));
    }
    SECTION("goal regions: their goal states are IK samples, so task_joint is the task heuristic")
    {
        FocalHeuristicQuery region = query;
        region.exactGoals = false;
        const auto h = makeFocalHeuristic("task_joint", region);
        REQUIRE(h);
        CHECK(plane.at(*h, start) == Approx(3.0));
        CHECK(plane.at(*h, other) == Approx(2.0));
    }
    SECTION("a hand starting at its goal position: the weight stays bounded")
    {
        // x is already right at the start: the start's task distance counts as FOCAL_MIN_START_TASK_DISTANCE.
        const std::size_t aligned = plane.add(3.0, -1.0);
        const auto h = makeFocalHeuristic("task_joint", plane.query(aligned, goal, true));
        REQUIRE(h);
        CHECK(plane.at(*h, aligned) == Approx(2.5));  // 0.5 x 5, the task term 0
        CHECK(plane.at(*h, other) == Approx(jointOther + (2.5 / FOCAL_MIN_START_TASK_DISTANCE) * 2.0));
    }
    SECTION("an unknown name is an error naming the parameter")
    {
        CHECK_THAT(inputErrorOf([&] { makeFocalHeuristic("euclid", query); }),
                   Catch::Contains("focal_heuristic") && Catch::Contains("euclid"));
    }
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
        for (const std::string focal : {"task", "joint", "task_joint", "task,joint", "joint,task_joint,task",
                                        "joint_clear", "joint,joint_clear"})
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
    const MgsRun joint = solveWith(grid, start, goal, "joint", true, 50.0);
    REQUIRE(task.status == ob::PlannerStatus::EXACT_SOLUTION);
    REQUIRE(summed.status == ob::PlannerStatus::EXACT_SOLUTION);
    REQUIRE(joint.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(summed.expansions < task.expansions);
    CHECK(joint.expansions < task.expansions);
    // Taking the orders in turn: every other pop follows the joint distance off the plateau.
    const MgsRun turns = solveWith(grid, start, goal, "task,joint", true, 50.0);
    REQUIRE(turns.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(turns.expansions < task.expansions);
}

TEST_CASE("An unknown focal_heuristic is an error naming the parameter", "[mgs][heuristic]")
{
    const GridProblem problem = makeProblem(OccupancyGrid(2, 4, 4), {0, 0, 0}, {3, 3, 0});
    MGS mgs(problem.si);
    CHECK(mgs.getFocalHeuristic() == "auto");  // the default (docs/mgs.md "Defaults")
    const std::string message = inputErrorOf([&] { mgs.setFocalHeuristic("euclid"); });
    CHECK_THAT(message, Catch::Contains("focal_heuristic") && Catch::Contains("euclid") &&
                            Catch::Contains("task_joint"));
    CHECK(mgs.getFocalHeuristic() == "auto");
    // Lists: each name known, none twice, at most MAX_FOCAL_ORDERS.
    mgs.setFocalHeuristic("joint,bfs_joint");
    CHECK(mgs.getFocalHeuristic() == "joint,bfs_joint");
    CHECK_THAT(inputErrorOf([&] { mgs.setFocalHeuristic("joint,,task"); }), Catch::Contains("unknown ''"));
    CHECK_THAT(inputErrorOf([&] { mgs.setFocalHeuristic("joint,joint"); }), Catch::Contains("listed twice"));
    CHECK_THAT(inputErrorOf([&] { mgs.setFocalHeuristic("auto,joint"); }), Catch::Contains("stands alone"));
    CHECK_THAT(inputErrorOf([&] { mgs.setFocalHeuristic("joint,task,bfs,bfs_joint,task_joint"); }),
               Catch::Contains("at most 4"));
    CHECK(mgs.getFocalHeuristic() == "joint,bfs_joint");
}

TEST_CASE("joint_clear: the joint distance over the clearance floor, and 'joint' without one",
          "[mgs][heuristic]")
{
    Plane plane;
    const std::size_t start = plane.add(0.0, 0.0), goal = plane.add(3.0, 4.0), other = plane.add(1.0, -2.0);
    FocalHeuristicQuery query = plane.query(start, goal, false);
    // The plane's two values are the base's x and y: the base-aware term is scale x floor distance.
    auto plain = std::make_shared<ScaledFloor>(1.0, 1.0), clear = std::make_shared<ScaledFloor>(2.0, 2.0);
    plain->prepare(3.0, 4.0);
    clear->prepare(3.0, 4.0);
    query.base = plain;
    query.baseDims = PlanarBaseDims{0, 1};
    const double straight = 0.5 * std::sqrt(4.0 + 36.0);

    SECTION("without a clearance floor it is 'joint' (the plain floor's term)")
    {
        const auto joint = makeFocalHeuristic("joint", query),
                   jointClear = makeFocalHeuristic("joint_clear", query);
        REQUIRE(joint);
        REQUIRE(jointClear);
        CHECK(plane.at(*joint, other) == Approx(straight));
        CHECK(plane.at(*jointClear, other) == Approx(straight));
    }
    SECTION("with one, its floor distance replaces the base's part")
    {
        query.baseClear = clear;
        const auto jointClear = makeFocalHeuristic("joint_clear", query);
        REQUIRE(jointClear);
        CHECK(plane.at(*jointClear, other) == Approx(2.0 * straight));
        CHECK(plane.at(*makeFocalHeuristic("joint", query), other) == Approx(straight));
        // Goal regions: no joint term at all, as for "joint".
        query.exactGoals = false;
        CHECK_FALSE(makeFocalHeuristic("joint_clear", query));
    }
    SECTION("no base at all: the admissible heuristic, as 'joint'")
    {
        query.base = nullptr;
        CHECK_FALSE(makeFocalHeuristic("joint_clear", query));
    }
}

TEST_CASE("joint,joint_clear: one order without a clearance floor, two within the bound with one",
          "[mgs][heuristic]")
{
    quietOmplLogs();
    auto grid = OccupancyGrid::random(2, 24, 24, 1, 0.3, 11);
    const Cell start{0, 0, 0}, goal{23, 23, 0};
    grid.setBlocked(start, false);
    grid.setBlocked(goal, false);
    const auto optimum = gridDijkstra(grid, start, goal, gridPrimitives(GridConnectivity::Eight, true));
    REQUIRE(optimum);
    // No clearance floor: the list orders FOCAL once, so the search is "joint"'s, expansion for expansion.
    const MgsRun joint = solveWith(grid, start, goal, "joint", false, 2.0);
    const MgsRun both = solveWith(grid, start, goal, "joint,joint_clear", false, 2.0);
    REQUIRE(both.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(both.expansions == joint.expansions);
    CHECK(both.states == joint.states);
    // Two floors (the grid's x and y as the base): both orders in turn, still within epsilon; the clearance
    // floor changes the search.
    // The clearance floor makes x steps dearer: a different order, not a rescaled one.
    const auto floor = std::make_shared<ScaledFloor>(1.0, 1.0),
               clear = std::make_shared<ScaledFloor>(4.0, 1.0);
    const MgsRun plainFloor = solveWith(grid, start, goal, "joint", false, 2.0, floor, clear);
    const MgsRun twoFloors = solveWith(grid, start, goal, "joint,joint_clear", false, 2.0, floor, clear);
    const MgsRun clearOnly = solveWith(grid, start, goal, "joint_clear", false, 2.0, floor, clear);
    for (const MgsRun* run : {&plainFloor, &twoFloors, &clearOnly})
    {
        REQUIRE(run->status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(run->reportedCost <= 2.0 * *optimum + 1e-9);
    }
    CHECK(clearOnly.expansions != plainFloor.expansions);
}
