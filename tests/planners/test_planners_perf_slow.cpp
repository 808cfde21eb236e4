// Throughput of the lattice planners on a 7-joint planar arm among circles (a cheap analytic checker, so the
// numbers measure the search core): expansions, nodes and motion checks per second.

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/WAStar.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <iostream>

#include "support/GridProblem.h"

namespace ob = ompl::base;
using namespace ompl_mgs;

namespace
{
    constexpr int JOINTS = 7;
    constexpr double LINK = 0.14;

    bool armValid(const ob::State* s)
    {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        struct Circle
        {
            double x, y, r;
        };
        static constexpr Circle circles[] = {{0.55, 0.25, 0.12}, {0.3, 0.6, 0.1}, {-0.4, 0.5, 0.15}};
        double x = 0, y = 0, a = 0;
        for (int j = 0; j < JOINTS; ++j)
        {
            a += q[j];
            const double nx = x + LINK * std::cos(a), ny = y + LINK * std::sin(a);
            for (const Circle& c : circles)
                for (double t : {0.5, 1.0})
                {
                    const double px = x + t * (nx - x), py = y + t * (ny - y);
                    if ((px - c.x) * (px - c.x) + (py - c.y) * (py - c.y) < c.r * c.r)
                        return false;
                }
            x = nx;
            y = ny;
        }
        return true;
    }

    void measure(const std::shared_ptr<LatticePlannerBase>& planner, const ob::ProblemDefinitionPtr& pdef,
                 const char* label)
    {
        planner->setProblemDefinition(pdef);
        planner->setup();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(5.0);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << label << ": " << status.asString() << " in " << s << " s, " << planner->expansions()
                  << " expansions (" << planner->expansions() / s << "/s), "
                  << planner->graph()->nodes().size() << " nodes (" << planner->graph()->nodes().size() / s
                  << "/s), " << planner->motionChecks() << " motion checks (" << planner->motionChecks() / s
                  << "/s), " << planner->graph()->nodes().memoryBytes() / 1048576.0 << " MiB node table"
                  << std::endl;
        // Solved or not within 5 s, the search must keep expanding at a rate far from pathological.
        CHECK(planner->expansions() / s > 1000.0);
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
            CHECK(pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
    }
}  // namespace

TEST_CASE("lattice planner throughput on a 7-joint arm", "[perf]")
{
    ompl_mgs::test::quietOmplLogs();
    auto space = std::make_shared<ob::RealVectorStateSpace>(JOINTS);
    space->setBounds(-3.14, 3.14);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(armValid);
    si->setStateValidityCheckingResolution(0.02 / space->getMaximumExtent());  // 0.02 rad steps
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    for (int j = 0; j < JOINTS; ++j)
    {
        start[j] = j == 0 ? -0.3 : 0.05;
        goal[j] = j == 0 ? 1.6 : -0.1;
    }
    REQUIRE(si->isValid(start.get()));
    REQUIRE(si->isValid(goal.get()));
    pdef->setStartAndGoalStates(start, goal);

    auto wastar = std::make_shared<WAStar>(si);
    wastar->setResolution(std::to_string(3.14159265358979 / 180.0));
    wastar->setWeight(10.0);
    measure(wastar, pdef, "WAStar w=10");
    pdef->clearSolutionPaths();

    auto wastar2 = std::make_shared<WAStar>(si);
    wastar2->setResolution(std::to_string(3.14159265358979 / 180.0));
    wastar2->setWeight(2.0);
    measure(wastar2, pdef, "WAStar w=2");
    pdef->clearSolutionPaths();

    auto focal = std::make_shared<FocalSearch>(si);
    focal->setResolution(std::to_string(3.14159265358979 / 180.0));
    focal->setEpsilon(50.0);
    measure(focal, pdef, "FocalSearch eps=50");
}
