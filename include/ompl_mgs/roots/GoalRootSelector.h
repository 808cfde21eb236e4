#pragma once
// The goal configurations as roots (paper, Algorithm 2, first lines): every valid goal state of the request,
// in the order given, up to the budget. When RootRequest::goalStates is empty and the goal is an OMPL
// GoalState or GoalStates, its states are used.

#include <ompl_mgs/roots/RootSelector.h>

namespace ompl_mgs
{
    class GoalRootSelector : public RootSelector
    {
      public:
        std::string name() const override { return "goal"; }
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;
    };

    /// The goal states of a request: RootRequest::goalStates, else those of an OMPL GoalState/GoalStates
    /// goal.
    std::vector<const ompl::base::State*> goalStatesOf(const RootRequest& request);
}  // namespace ompl_mgs
