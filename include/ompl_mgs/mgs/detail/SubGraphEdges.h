#pragma once
// The edges a connect sub-graph has generated (each collision-free successor motion and each connecting
// edge), kept so that MergeSubGraphs (paper, Algorithm 3) can walk the absorbed graph from the merge point.
// The anchor never stores edges: it always receives and is never walked.

#include <ompl_mgs/search/NodeId.h>

#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    struct SubGraphEdge
    {
        NodeId a;
        NodeId b;
        double cost;
    };

    class SubGraphEdges
    {
      public:
        void add(NodeId a, NodeId b, double cost) { edges_.push_back(SubGraphEdge{a, b, cost}); }
        void append(const SubGraphEdges& other)
        {
            edges_.insert(edges_.end(), other.edges_.begin(), other.edges_.end());
        }
        const std::vector<SubGraphEdge>& all() const { return edges_; }
        std::size_t size() const { return edges_.size(); }
        void clear()
        {
            edges_.clear();
            edges_.shrink_to_fit();
        }

      private:
        std::vector<SubGraphEdge> edges_;
    };

    /// Undirected adjacency of an edge list in compressed rows over node ids below nodeCount, built once per
    /// merge. Neighbours of a node keep the order in which their edges were stored (deterministic BFS).
    class SubGraphAdjacency
    {
      public:
        struct Neighbour
        {
            NodeId node;
            double cost;
        };

        SubGraphAdjacency(const SubGraphEdges& edges, std::size_t nodeCount);
        const Neighbour* begin(NodeId id) const { return neighbours_.data() + offsets_[id]; }
        const Neighbour* end(NodeId id) const { return neighbours_.data() + offsets_[std::size_t(id) + 1]; }

      private:
        std::vector<std::uint32_t> offsets_;
        std::vector<Neighbour> neighbours_;
    };
}  // namespace ompl_mgs
