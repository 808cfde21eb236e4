#pragma once
// Counters and time split of one MGS search; the planner reports them as PlannerData properties (state and
// motion checks are the LatticeGraph's).

#include <cstddef>
#include <cstdint>

namespace ompl_mgs
{
    struct MgsStats
    {
        std::size_t expansions{0};
        std::size_t anchorExpansions{0};
        std::size_t connectExpansions{0};
        std::size_t anchorReopened{0};  ///< anchor states expanded again after a cheaper path was found
        std::size_t merges{0};
        std::size_t subgraphs{0};        ///< sub-graphs the search started with (anchor included)
        std::size_t goalSearchesRestarted{0};  ///< goal searches begun again after a merge left the goal behind
        std::size_t connectAttempts{0};  ///< motions checked by TryToConnect
        std::size_t connections{0};      ///< of which collision-free
        std::uint64_t lazyInvalid{0};    ///< edges found invalid when checked lazily
        std::size_t keyRefreshes{0};     ///< h_connect re-evaluations on pop
        std::size_t keysRaised{0};       ///< of which found stale (the key rose and the state was requeued)
        double timeExpand{0.0};          ///< successor generation and checks, queue updates
        double timeConnect{0.0};         ///< TryToConnect (nearest frontier queries and motion checks)
        double timeMerge{0.0};           ///< MergeSubGraphs
        double timeBookkeeping{0.0};     ///< frontier index updates, h_connect keys, closed-elsewhere tests
        double timeKeys{0.0};            ///< of which h_connect keys (nearest-frontier queries)
    };
}  // namespace ompl_mgs
