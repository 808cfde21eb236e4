#pragma once
// Lazy edge evaluation, one search's side: per node, the offers made to it (from, g, edge cost), i.e. every
// relaxation of a successor edge by an expanded state and every edge a merge adds. When a node's parent edge
// turns out invalid it is re-parented from its best remaining offer. An offer keeps the g it was made with:
// the offering state's g never rises above it later (docs/search_core.md, "Lazy edges"), so parent chains
// stay consistent (g(child) >= g(parent) + cost). Offers live in one arena as singly linked lists (no
// allocation per node).

#include <ompl_mgs/search/EdgeValidity.h>
#include <ompl_mgs/search/NodeId.h>

#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    class EdgeOffers
    {
      public:
        struct Offer
        {
            NodeId from{INVALID_NODE};
            double g{0.0};
            double cost{0.0};
        };

        /// Records that `from` offered to reach `to` with g (edge cost `cost`).
        void offer(NodeId to, NodeId from, double g, double cost);
        /// The smallest-g offer to `to` whose edge is not known invalid in `edges` (in the offer's direction,
        /// or with `either` in both); ties: the latest offer. False if none.
        bool best(NodeId to, Offer& out, const EdgeValidity& edges, bool either) const;

        std::size_t size() const { return offers_.size(); }
        void clear();

      private:
        struct Entry
        {
            NodeId from;
            std::uint32_t next;
            double g;
            double cost;
        };
        std::vector<std::uint32_t> head_;
        std::vector<Entry> offers_;
    };
}  // namespace ompl_mgs
