#pragma once
// Book-keeping for lazy edge evaluation (parameter lazy_edges): what is known about directed edges (valid,
// invalid, not checked yet) and, per node, the offers made to it (from, g, edge cost): every relaxation
// of a successor edge by an expanded state and every edge a merge adds. When a node's parent edge turns out
// invalid it is re-parented from its best remaining offer. An offer keeps the g it was made with: the
// offering state's g never rises above it later (see docs/search_core.md, "Lazy edges"), so parent
// chains stay consistent (g(child) >= g(parent) + cost).
// Lookups only (no iteration over the hash), so nothing here can make a search depend on memory layout.

#include <ompl_mgs/search/NodeId.h>

#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    enum class EdgeState : unsigned char
    {
        Unknown = 0,
        Valid = 1,
        Invalid = 2
    };

    class LazyEdges
    {
      public:
        LazyEdges();

        EdgeState state(NodeId from, NodeId to) const;
        void setState(NodeId from, NodeId to, EdgeState state);
        bool invalid(NodeId from, NodeId to) const { return state(from, to) == EdgeState::Invalid; }
        bool valid(NodeId from, NodeId to) const { return state(from, to) == EdgeState::Valid; }
        /// Either direction (MGS walks merged edges both ways): Invalid wins, then Valid, else Unknown.
        EdgeState stateEither(NodeId a, NodeId b) const;

        /// Records that from offered to reach `to` with g (edge cost `cost`).
        void offer(NodeId to, NodeId from, double g, double cost);

        struct Offer
        {
            NodeId from{INVALID_NODE};
            double g{0.0};
            double cost{0.0};
        };
        /// The smallest-g offer to `to` whose edge is not known invalid (ties: the latest offer); false if
        /// none.
        bool best(NodeId to, Offer& out) const { return best(to, out, *this, false); }
        /// As best(), edge states taken from `states` (in one direction or, with either, both).
        bool best(NodeId to, Offer& out, const LazyEdges& states, bool either) const;

        std::size_t knownEdges() const { return used_; }
        std::size_t offers() const { return offers_.size(); }
        void clear();

      private:
        struct Entry
        {
            NodeId from;
            std::uint32_t next;
            double g;
            double cost;
        };
        static std::uint64_t key(NodeId from, NodeId to)
        {
            return (std::uint64_t(from) << 32) | std::uint64_t(to);
        }
        void grow();

        // Open addressing, linear probing; a slot holds the key, its state in a parallel array.
        std::vector<std::uint64_t> keys_;
        std::vector<EdgeState> states_;
        std::size_t used_{0};
        // Offers as singly linked lists in one arena (no allocation per node).
        std::vector<std::uint32_t> head_;
        std::vector<Entry> offers_;
    };
}  // namespace ompl_mgs
