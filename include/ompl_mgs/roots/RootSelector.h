#pragma once
// Root selection for Multi-Graph Search (paper: Algorithm 1, line "GetRoots"; Algorithm 2).
// A RootSelector proposes the configurations the connect searches grow from. The anchor search is always
// rooted at the start, so a selector never returns the start and never more than RootRequest::maxRoots
// states.

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// What a selector is asked for one planning query.
    struct RootRequest
    {
        ompl::base::SpaceInformationPtr si;
        const ompl::base::State* start{nullptr};
        /// The goal configurations when the goal is given as states; empty for a pose or region goal.
        std::vector<const ompl::base::State*> goalStates;
        const ompl::base::Goal* goal{nullptr};
        /// Budget m - 1: the anchor (start) is not counted.
        std::size_t maxRoots{0};
        /// The planner's termination condition (null: none). A selector that computes (workspace, planar)
        /// checks it before each stage and each attractor and, once it fires, returns what it has: the goal
        /// roots and the attractors mapped so far (RootSelectionStats::stopped).
        const ompl::base::PlannerTerminationCondition* ptc{nullptr};
    };

    /// What the last selectRoots() call did, for the planner to report as run properties.
    struct RootSelectionStats
    {
        double seconds{0.0};               ///< wall time of the whole selection
        double gridSeconds{0.0};           ///< of which building the occupancy grid (0 when cached)
        double bfsSeconds{0.0};            ///< of which the backward BFS and forward rollout
        double ikSeconds{0.0};             ///< of which differential IK and validity checks
        std::size_t attractorsFound{0};    ///< workspace attractors (backward and forward, deduplicated)
        std::size_t forwardAttractors{0};  ///< of which collected by the forward rollout
        std::size_t ikFailures{0};         ///< attractors dropped because differential IK did not converge
        std::size_t invalidConfigurations{0};  ///< attractors dropped because the IK answer was invalid
        std::size_t attractorsValid{0};        ///< attractors mapped to valid configurations
        std::size_t goalRoots{0};              ///< roots that are goal states
        std::size_t rootsReturned{0};          ///< size of the answer
        bool stopped{false};  ///< RootRequest::ptc fired: attractors were left untried (or the grid unbuilt)
    };

    class RootSelector
    {
      public:
        virtual ~RootSelector() = default;
        virtual std::string name() const = 0;
        /// Valid configurations of request.si's space, in a deterministic order; never more than maxRoots.
        virtual std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) = 0;
        /// Counts and timing of the last selectRoots() call (zeros for selectors that compute nothing).
        virtual RootSelectionStats lastStats() const { return stats_; }

      protected:
        RootSelectionStats stats_;
    };

    using RootSelectorPtr = std::shared_ptr<RootSelector>;
}  // namespace ompl_mgs
