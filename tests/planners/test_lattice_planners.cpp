// Behaviour of the lattice planners as OMPL planners: statuses, continuation, clear(), determinism,
// wrap-around, exact goals, re-checked motions, planner data and parameters.

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Time.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/WAStar.h>
#include <ompl_mgs/search/LatticeGraph.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstring>

#include "support/GridProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;
using namespace ompl_mgs::test;

namespace
{
    constexpr double PI = 3.14159265358979323846;

    GridProblem mazeProblem(std::uint32_t seed, int n = 30)
    {
        auto grid = OccupancyGrid::random(2, n, n, 1, 0.3, seed);
        grid.setBlocked({0, 0, 0}, false);
        grid.setBlocked({n - 1, n - 1, 0}, false);
        return makeGridProblem(grid, {0, 0, 0}, {n - 1, n - 1, 0});
    }

    std::shared_ptr<WAStar> gridWAStar(const GridProblem& p, double weight)
    {
        auto planner = std::make_shared<WAStar>(p.si);
        planner->setResolution("1");
        planner->setPrimitives(
            gridPrimitives(p.grid.dims() == 2 ? GridConnectivity::Eight : GridConnectivity::TwentySix, true));
        planner->setGoalThreshold(0.0);
        planner->setWeight(weight);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        return planner;
    }

    std::vector<double> pathValues(const ob::ProblemDefinitionPtr& pdef)
    {
        std::vector<double> out;
        auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            std::vector<double> v;
            pdef->getSpaceInformation()->getStateSpace()->copyToReals(v, path->getState(i));
            out.insert(out.end(), v.begin(), v.end());
        }
        return out;
    }

    // A 3-joint planar arm as a compound of SO2 joints, every state valid unless the lambda says otherwise.
    ob::SpaceInformationPtr armSpace(std::function<bool(const ob::State*)> valid)
    {
        auto space = std::make_shared<ob::CompoundStateSpace>();
        for (int i = 0; i < 3; ++i)
            space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::move(valid));
        si->setStateValidityCheckingResolution(0.002);
        si->setup();
        return si;
    }

    ob::State* armState(const ob::SpaceInformationPtr& si, double a, double b, double c)
    {
        ob::State* s = si->allocState();
        std::vector<double> v{a, b, c};
        si->getStateSpace()->copyFromReals(s, v);
        return s;
    }

    struct NotARegion : public ob::Goal
    {
        explicit NotARegion(const ob::SpaceInformationPtr& si) : ob::Goal(si) {}
        bool isSatisfied(const ob::State*) const override { return false; }
    };
}  // namespace

TEST_CASE("a lattice without a path is reported as exhausted, not as a timeout", "[planners]")
{
    quietOmplLogs();
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S..#...", "...#...", "...#..G"}, &s, &g);
    const auto problem = makeGridProblem(grid, s, g);
    for (int kind = 0; kind < 2; ++kind)
    {
        ob::PlannerPtr planner;
        if (kind == 0)
            planner = gridWAStar(problem, 1.0);
        else
        {
            auto focal = std::make_shared<FocalSearch>(problem.si);
            focal->setResolution("1");
            focal->setPrimitives(gridPrimitives(GridConnectivity::Eight, true));
            focal->setProblemDefinition(problem.pdef);
            planner = focal;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(30.0);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        CHECK(status == ob::PlannerStatus::ABORT);
        CHECK(seconds < 5.0);
    }
}

TEST_CASE("the same problem twice gives the same path bit for bit", "[planners]")
{
    quietOmplLogs();
    for (std::uint32_t seed : {3u, 4u, 5u})
    {
        const auto a = mazeProblem(seed);
        const auto b = mazeProblem(seed);
        auto pa = gridWAStar(a, 2.0);
        auto pb = gridWAStar(b, 2.0);
        const ob::PlannerStatus sa = pa->solve(10.0);
        const ob::PlannerStatus sb = pb->solve(10.0);
        REQUIRE(ob::PlannerStatus::StatusType(sa) == ob::PlannerStatus::StatusType(sb));
        if (sa != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        const auto va = pathValues(a.pdef);
        const auto vb = pathValues(b.pdef);
        REQUIRE(va.size() == vb.size());
        CHECK(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0);
        CHECK(pa->expansions() == pb->expansions());
        CHECK(pa->motionChecks() == pb->motionChecks());
    }
}

TEST_CASE("a second solve() continues the search and clear() restarts it", "[planners]")
{
    quietOmplLogs();
    // An open 3D grid with a wall: a search of a few thousand expansions.
    OccupancyGrid grid(3, 20, 20, 20);
    for (int x = 0; x < 20; ++x)
        for (int y = 0; y < 18; ++y)
            grid.setBlocked({x, y, 10}, true);
    const Cell s{2, 2, 2}, g{17, 3, 17};

    const auto full = makeGridProblem(grid, s, g);
    auto reference = gridWAStar(full, 1.0);
    REQUIRE(reference->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const std::size_t fullChecks = full.checker->calls();
    const double fullLength = full.pdef->getSolutionPath()->length();
    REQUIRE(reference->expansions() > 200);

    const auto split = makeGridProblem(grid, s, g);
    auto planner = gridWAStar(split, 1.0);
    const auto& checker = split.checker;
    const ob::PlannerTerminationCondition half([&] { return checker->calls() > fullChecks / 2; });
    REQUIRE(planner->solve(half) == ob::PlannerStatus::TIMEOUT);
    const std::uint64_t firstExpansions = planner->expansions();
    CHECK(firstExpansions > 0);
    REQUIRE(planner->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);
    // Continued, not restarted: the work of both calls together is about that of one uninterrupted run.
    CHECK(planner->expansions() > firstExpansions);
    CHECK(split.checker->calls() < fullChecks + fullChecks / 10);
    CHECK(split.pdef->getSolutionPath()->length() == Approx(fullLength).epsilon(1e-12));

    // After clear() the planner starts from scratch and finds the same optimum.
    planner->clear();
    split.pdef->clearSolutionPaths();
    CHECK(planner->expansions() == 0);
    REQUIRE(planner->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(planner->expansions() == reference->expansions());
    CHECK(split.pdef->getSolutionPath()->length() == Approx(fullLength).epsilon(1e-12));
}

TEST_CASE("a new problem definition restarts the search", "[planners]")
{
    quietOmplLogs();
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S....", "####.", "G...."}, &s, &g);
    const auto first = makeGridProblem(grid, s, g);
    auto planner = gridWAStar(first, 1.0);
    REQUIRE(planner->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto second = makeGridProblem(grid, g, {4, 0, 0});
    planner->setProblemDefinition(second.pdef);
    REQUIRE(planner->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    auto path = second.pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<double> a, b;
    second.si->getStateSpace()->copyToReals(a, path->getState(0));
    second.si->getStateSpace()->copyToReals(b, path->getState(path->getStateCount() - 1));
    CHECK(a == std::vector<double>{0.0, 2.0});
    CHECK(b == std::vector<double>{4.0, 0.0});
}

TEST_CASE("SO2 joints wrap: the search goes the short way round", "[planners][so2]")
{
    quietOmplLogs();
    auto si = armSpace([](const ob::State*) { return true; });
    ob::State* start = armState(si, 170.0 * PI / 180.0, 0.0, 0.0);
    ob::State* goal = armState(si, -170.0 * PI / 180.0, 0.0, 0.0);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    pdef->setGoalState(goal, 1e-9);
    auto planner = std::make_shared<WAStar>(si);
    planner->setWeight(1.0);
    planner->setEdgeCost("length");
    planner->setProblemDefinition(pdef);
    planner->setup();
    REQUIRE(planner->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    // 20 degrees the short way (340 the long way); SO2 distance of each step is the short way too.
    CHECK(path->length() == Approx(20.0 * PI / 180.0).epsilon(1e-9));
    CHECK(si->distance(path->getState(path->getStateCount() - 1), goal) == 0.0);
    // Every intermediate state passes through +-180 degrees, never through 0.
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
    {
        const double a =
            path->getState(i)->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(0)->value;
        CHECK(std::fabs(a) >= 169.0 * PI / 180.0);
    }
    si->freeState(start);
    si->freeState(goal);
}

TEST_CASE("an off-lattice goal is reached exactly through a checked straight motion", "[planners][goal]")
{
    quietOmplLogs();
    // A 3-joint arm with a forbidden band on joint 0 the path must go around (through joint 1 moves).
    auto si = armSpace(
        [](const ob::State* s)
        {
            const auto* c = s->as<ob::CompoundState>();
            const double a = c->as<ob::SO2StateSpace::StateType>(0)->value;
            const double b = c->as<ob::SO2StateSpace::StateType>(1)->value;
            return !(a > 0.3 && a < 0.4 && b < 0.5);
        });
    ob::State* start = armState(si, 0.0, 0.0, 0.0);
    ob::State* goal = armState(si, 0.7123456, 0.0312345, -0.2987654);
    for (int kind = 0; kind < 2; ++kind)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->addStartState(start);
        pdef->setGoalState(goal, 1e-9);
        ob::PlannerPtr planner;
        if (kind == 0)
        {
            auto w = std::make_shared<WAStar>(si);
            w->setWeight(2.0);
            planner = w;
        }
        else
            planner = std::make_shared<FocalSearch>(si);
        planner->setProblemDefinition(pdef);
        planner->setup();
        REQUIRE(planner->solve(20.0) == ob::PlannerStatus::EXACT_SOLUTION);
        auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
        const ob::State* last = path->getState(path->getStateCount() - 1);
        std::vector<double> a, b;
        si->getStateSpace()->copyToReals(a, last);
        si->getStateSpace()->copyToReals(b, goal);
        CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
        CHECK(path->check());
        // Each motion is valid at a 4x finer resolution as well.
        auto fine =
            armSpace(si->getStateValidityChecker() ? [si](const ob::State* s) { return si->isValid(s); }
                                                   : std::function<bool(const ob::State*)>());
        fine->setStateValidityCheckingResolution(0.0005);
        fine->setup();
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
            CHECK(fine->checkMotion(path->getState(i - 1), path->getState(i)));
    }
    si->freeState(start);
    si->freeState(goal);
}

TEST_CASE("grid paths are valid when re-checked at a 4x finer resolution", "[planners]")
{
    quietOmplLogs();
    int checked = 0;
    for (std::uint32_t seed = 40; seed < 55; ++seed)
    {
        const auto problem = mazeProblem(seed, 25);
        auto planner = std::make_shared<FocalSearch>(problem.si);
        planner->setResolution("1");
        planner->setPrimitives(gridPrimitives(GridConnectivity::Eight, true));
        planner->setGoalThreshold(1.5);
        planner->setEpsilon(3.0);
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        if (planner->solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        const auto fine = makeGridProblem(problem.grid, problem.start, problem.goal, 0.025);
        auto path = problem.pdef->getSolutionPath()->as<og::PathGeometric>();
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
            CHECK(fine.si->checkMotion(path->getState(i - 1), path->getState(i)));
        ++checked;
    }
    CHECK(checked > 5);
}

TEST_CASE("statuses: invalid start, invalid goal, unrecognised goal, node cap", "[planners][status]")
{
    quietOmplLogs();
    Cell s, g;
    const auto grid = OccupancyGrid::fromAscii({"S....#", ".....#", "....#G"}, &s, &g);
    {
        auto problem = makeGridProblem(grid, {5, 0, 0}, {0, 2, 0});  // start on an obstacle
        auto planner = gridWAStar(problem, 1.0);
        CHECK(planner->solve(1.0) == ob::PlannerStatus::INVALID_START);
    }
    {
        auto problem = makeGridProblem(grid, s, {5, 1, 0});  // goal on an obstacle
        auto planner = gridWAStar(problem, 1.0);
        CHECK(planner->solve(1.0) == ob::PlannerStatus::INVALID_GOAL);
    }
    {
        auto problem = makeGridProblem(grid, s, {3, 2, 0});
        problem.pdef->setGoal(std::make_shared<NotARegion>(problem.si));
        auto planner = gridWAStar(problem, 1.0);
        CHECK(planner->solve(1.0) == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    {
        OccupancyGrid open(2, 40, 40);
        auto problem = makeGridProblem(open, {0, 0, 0}, {39, 39, 0});
        auto planner = gridWAStar(problem, 1.0);
        planner->setMaxNodes(50);
        CHECK(planner->solve(10.0) == ob::PlannerStatus::ABORT);
        CHECK(planner->graph()->nodes().size() == 50);
        CHECK(planner->graph()->capReached());
    }
}

TEST_CASE("planner data: vertices, edges and the run properties", "[planners][data]")
{
    quietOmplLogs();
    const auto problem = mazeProblem(7, 12);
    {
        // Lazy states (the default): seen nodes whose check failed are no vertices; still one tree.
        auto lazy = gridWAStar(problem, 1.0);
        REQUIRE(lazy->getLazyStates());
        lazy->solve(10.0);
        ob::PlannerData lazyData(problem.si);
        lazy->getPlannerData(lazyData);
        CHECK(lazyData.numEdges() == lazyData.numVertices() - 1);
        CHECK(lazyData.numVertices() <= lazy->graph()->nodes().size() - lazy->graph()->invalidNodes());
    }
    auto planner = gridWAStar(problem, 1.0);
    planner->setLazyStates(false);  // eager: every node in the table was checked when generated
    planner->solve(10.0);
    ob::PlannerData data(problem.si);
    planner->getPlannerData(data);
    CHECK(data.properties.at("expansions INTEGER") == std::to_string(planner->expansions()));
    CHECK(data.properties.at("generated INTEGER") == std::to_string(planner->generated()));
    CHECK(data.properties.at("motion_checks INTEGER") == std::to_string(planner->motionChecks()));
    CHECK(data.properties.at("state_checks INTEGER") == std::to_string(planner->stateChecks()));
    CHECK(data.properties.count("collision_checks INTEGER") == 0);  // each counter once
    CHECK(data.properties.at("nodes INTEGER") == std::to_string(planner->graph()->nodes().size()));
    // Every valid node is reached; invalid lattice points stay in the table only (their verdict cached).
    CHECK(data.numVertices() == planner->graph()->nodes().size() - planner->graph()->invalidNodes());
    CHECK(data.numEdges() == data.numVertices() - 1);  // a search tree
    CHECK(data.numStartVertices() == 1);
    CHECK(planner->getName() == "WAStar");
    CHECK(FocalSearch(problem.si).getName() == "FocalSearch");
}

TEST_CASE("parameters are set as strings and bad ones are rejected with the key named", "[planners][params]")
{
    quietOmplLogs();
    const auto problem = mazeProblem(1, 10);
    WAStar planner(problem.si);
    CHECK(planner.params().setParam("weight", "2.5"));
    CHECK(planner.getWeight() == 2.5);
    CHECK(planner.params().setParam("resolution", "0.5,0.25"));
    CHECK(planner.getResolution() == "0.5,0.25");
    CHECK(planner.params().setParam("edge_cost", "uniform"));
    CHECK(planner.getEdgeCost() == "uniform");
    CHECK(planner.params().setParam("max_nodes", "1234"));
    CHECK(planner.getMaxNodes() == 1234u);
    for (const char* key :
         {"long_steps", "short_steps", "adaptive_threshold", "goal_threshold", "heuristic", "reopen"})
        CHECK(planner.params().hasParam(key));
    CHECK_THROWS_AS(planner.setWeight(0.5), InputError);
    CHECK_THROWS_AS(planner.setEdgeCost("cheap"), InputError);
    CHECK_THROWS_AS(planner.setResolution("0.1,x"), InputError);
    try
    {
        planner.setEdgeCost("cheap");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "WAStar: edge_cost");
    }
    FocalSearch focal(problem.si);
    CHECK(focal.params().setParam("epsilon", "5"));
    CHECK(focal.getEpsilon() == 5.0);
    CHECK_THROWS_AS(focal.setEpsilon(0.9), InputError);

    // A resolution with the wrong number of values fails at setup().
    WAStar wrong(problem.si);
    wrong.setResolution("1,1,1");
    wrong.setProblemDefinition(problem.pdef);
    CHECK_THROWS_AS(wrong.setup(), InputError);
}

TEST_CASE("spaces the lattice cannot represent are rejected at setup()", "[planners]")
{
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    WAStar planner(si);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    planner.setProblemDefinition(pdef);
    try
    {
        planner.setup();
        FAIL("setup() accepted SE3");
    }
    catch (const InputError& e)
    {
        CHECK_THAT(std::string(e.what()), Catch::Contains("SO3"));
    }
}
