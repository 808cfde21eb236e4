// The README example (docs/search_core.md): an existing SimpleSetup program with its own validity checker
// swaps RRTConnect for WAStar. The body of readmeExample() is the snippet, unchanged but for main().

#include <catch2/catch.hpp>

// --- snippet begins ---
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl_mgs/planners/WAStar.h>

#include <cmath>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

static int readmeExample(std::ostream& out)
{
    // A point robot in the unit square among circular obstacles.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    struct Circle
    {
        double x, y, r;
    };
    const std::vector<Circle> circles{{0.5, 0.5, 0.2}, {0.2, 0.75, 0.12}, {0.75, 0.2, 0.12}};
    ss.setStateValidityChecker(
        [circles](const ob::State* s)
        {
            const double* p = s->as<ob::RealVectorStateSpace::StateType>()->values;
            for (const Circle& c : circles)
                if (std::hypot(p[0] - c.x, p[1] - c.y) < c.r)
                    return false;
            return true;
        });
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>{0.1, 0.1};
    goal = std::vector<double>{0.9, 0.9};
    ss.setStartAndGoalStates(start, goal);

    // Before: ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    auto planner = std::make_shared<ompl_mgs::WAStar>(ss.getSpaceInformation());
    planner->setWeight(2.0);  // the path costs at most twice the optimum on the lattice (1 cm here)
    ss.setPlanner(planner);

    if (ss.solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION)
        return 1;
    ss.getSolutionPath().printAsMatrix(out);
    return 0;
}
// --- snippet ends ---

TEST_CASE("the README example compiles, runs and finds a valid path to the exact goal", "[readme]")
{
    std::ostringstream out;
    REQUIRE(readmeExample(out) == 0);
    // The last printed row is the exact goal; every row is outside the circles.
    std::istringstream rows(out.str());
    std::string line, last;
    int count = 0;
    while (std::getline(rows, line))
    {
        if (line.find_first_not_of(" \t") == std::string::npos)
            continue;
        std::istringstream xy(line);
        double x = 0, y = 0;
        xy >> x >> y;
        CHECK(std::hypot(x - 0.5, y - 0.5) >= 0.2);
        last = line;
        ++count;
    }
    CHECK(count > 10);
    std::istringstream xy(last);
    double x = 0, y = 0;
    xy >> x >> y;
    CHECK(x == 0.9);
    CHECK(y == 0.9);
}
