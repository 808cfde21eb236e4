#pragma once
// The knobs of one MGS search (the planner maps its declared parameters onto these).

#include <cstddef>
#include <cstdint>
#include <limits>

namespace ompl_mgs
{
    struct MgsSettings
    {
        /// Suboptimality bound of the anchor's focal search (>= 1).
        double epsilon = 50.0;
        /// m: sub-graphs including the anchor (1 = focal search alone), at most 64.
        unsigned int maxSubgraphs = 10;
        /// TryToConnect only tries frontier states within this distance (joint-space, the lattice metric);
        /// infinity is the paper's rule (the nearest frontier state, however far).
        double connectRadius = std::numeric_limits<double>::infinity();
        /// Lazy re-evaluation of stale h_connect keys when a connect search pops (see docs/mgs.md).
        bool refreshConnectKeys = true;
        /// Re-evaluations allowed per pop before the best seen is taken.
        unsigned int keyRefreshBudget = 8;
        /// Lazy h_connect: a successor enters a connect search with the lower bound key(parent) - d(parent,
        /// s) (triangle inequality) instead of a nearest-frontier query; its true key is computed when it
        /// comes to the top (the refresh on pop), so states never popped cost no query.
        bool lazyConnectKeys = false;
        /// h_connect keys may come from a frontier state up to (1 + this) times farther than the nearest one
        /// (a KD-tree query that prunes more); 0 = exact.
        double keyApproximation = 2.0;
        /// TryToConnect may pick a frontier state up to (1 + this) times farther than the nearest one within
        /// connectRadius (the same cheaper KD-tree query); 0 = the paper's nearest state.
        double connectApproximation = 0.0;
        /// Reopen anchor states that are reached again with a smaller g. Needed for the bound of Theorem 1
        /// under focal ordering; off gives the at-most-twice bound of Theorem 2 unconditionally.
        bool reopenInAnchor = true;
        /// Stop after this many expansions (anchor and connect; 0 = no limit).
        std::uint64_t maxExpansions = 0;
        /// Lazy edges: successor motions are checked when the successor is popped, not when it is generated
        /// (TryToConnect, goal and off-lattice edges stay eager).
        bool lazyEdges = false;
        /// With lazyEdges, connect searches are lazy too (false: the anchor only; docs/mgs.md).
        bool lazyConnect = true;
        /// Record (node, sub-graph) of every expansion (figures, tests).
        bool logExpansions = false;
    };
}  // namespace ompl_mgs
