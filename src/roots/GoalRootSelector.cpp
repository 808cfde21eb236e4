#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/GoalRootSelector.h>

#include <chrono>

std::vector<const ompl::base::State*> ompl_mgs::goalStatesOf(const RootRequest& request)
{
    if (!request.goalStates.empty() || request.goal == nullptr)
        return request.goalStates;
    std::vector<const ompl::base::State*> states;
    // GoalStates derives from GoalSampleableRegion, GoalState too; test the more specific one first.
    if (const auto* many = dynamic_cast<const ompl::base::GoalStates*>(request.goal))
    {
        for (std::size_t i = 0; i < many->getStateCount(); ++i)
            states.push_back(many->getState(i));
    }
    else if (const auto* one = dynamic_cast<const ompl::base::GoalState*>(request.goal))
        states.push_back(one->getState());
    return states;
}

std::vector<ompl::base::ScopedState<>> ompl_mgs::GoalRootSelector::selectRoots(const RootRequest& request)
{
    const auto begin = std::chrono::steady_clock::now();
    if (!request.si)
        throw InputError("GoalRootSelector", "RootRequest::si is null");
    stats_ = RootSelectionStats{};
    std::vector<ompl::base::ScopedState<>> roots;
    for (const ompl::base::State* goal : goalStatesOf(request))
    {
        if (roots.size() >= request.maxRoots)
            break;
        if (!request.si->satisfiesBounds(goal) || !request.si->isValid(goal))
        {
            OMPL_WARN("GoalRootSelector: an invalid goal state is not used as a root");
            continue;
        }
        roots.emplace_back(request.si->getStateSpace(), goal);
    }
    stats_.goalRoots = roots.size();
    stats_.rootsReturned = roots.size();
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return roots;
}
