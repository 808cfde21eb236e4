#pragma once
// What is known of directed lattice edges: valid, invalid or not checked yet. One per query, owned by the
// LatticeGraph and shared by every search over it (weighted A*, each MGS sub-graph), so that no motion is
// checked twice. Lookups only (the hash is never iterated), so it cannot make a search depend on memory
// layout.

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

    class EdgeValidity
    {
      public:
        EdgeValidity();

        EdgeState state(NodeId from, NodeId to) const;
        void setState(NodeId from, NodeId to, EdgeState state);
        bool invalid(NodeId from, NodeId to) const { return state(from, to) == EdgeState::Invalid; }
        bool valid(NodeId from, NodeId to) const { return state(from, to) == EdgeState::Valid; }
        /// Either direction (MGS walks merged edges both ways): Invalid wins, then Valid, else Unknown.
        EdgeState stateEither(NodeId a, NodeId b) const;

        std::size_t knownEdges() const { return used_; }
        void clear();

      private:
        static std::uint64_t key(NodeId from, NodeId to)
        {
            return (std::uint64_t(from) << 32) | std::uint64_t(to);
        }
        void grow();

        // Open addressing, linear probing, at most half full; a slot holds the key, its state a parallel
        // array.
        std::vector<std::uint64_t> keys_;
        std::vector<EdgeState> states_;
        std::size_t used_{0};
    };
}  // namespace ompl_mgs
