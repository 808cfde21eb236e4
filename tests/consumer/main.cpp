// A user's existing SimpleSetup program with its own validity checker, planning with ompl_mgs planners.
// Built against the *installed* package; exits 0 only when both planners solve exactly.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/WAStar.h>

#include <cmath>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    // The user's own checker: a disc obstacle in the middle of the unit square.
    ss.setStateValidityChecker([](const ob::State* s) {
        const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return std::hypot(v[0] - 0.5, v[1] - 0.5) > 0.2;
    });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.1; start[1] = 0.5;
    goal[0] = 0.9;  goal[1] = 0.5;
    ss.setStartAndGoalStates(start, goal);

    int failures = 0;
    for (const ob::PlannerPtr& planner : {ob::PlannerPtr(std::make_shared<ompl_mgs::WAStar>(ss.getSpaceInformation())),
                                          ob::PlannerPtr(std::make_shared<ompl_mgs::MGS>(ss.getSpaceInformation()))})
    {
        ss.clear();
        ss.setPlanner(planner);
        const ob::PlannerStatus status = ss.solve(5.0);
        std::cout << planner->getName() << ": " << status.asString() << ", path length "
                  << (ss.haveExactSolutionPath() ? ss.getSolutionPath().length() : -1.0) << "\n";
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            ++failures;
    }
    return failures == 0 ? 0 : 1;
}
