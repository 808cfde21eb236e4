#pragma once
// The per-search records of nodes of a shared NodeTable: g-value, parent and OPEN/CLOSED status.
// Dense arrays indexed by NodeId, grown on demand, so every search (or MGS sub-graph) keeps its own.

#include <ompl_mgs/search/NodeId.h>

#include <limits>
#include <vector>

namespace ompl_mgs
{
    enum class NodeStatus : unsigned char
    {
        Unseen = 0,
        Open = 1,
        Closed = 2
    };

    class SearchRecords
    {
      public:
        /// Makes ids below size addressable (new ones Unseen, g = infinity).
        void ensure(std::size_t size)
        {
            if (size > g_.size())
            {
                g_.resize(size, std::numeric_limits<double>::infinity());
                parent_.resize(size, INVALID_NODE);
                status_.resize(size, NodeStatus::Unseen);
            }
        }
        std::size_t size() const { return g_.size(); }

        double g(NodeId id) const
        {
            return id < g_.size() ? g_[id] : std::numeric_limits<double>::infinity();
        }
        NodeId parent(NodeId id) const { return id < parent_.size() ? parent_[id] : INVALID_NODE; }
        NodeStatus status(NodeId id) const { return id < status_.size() ? status_[id] : NodeStatus::Unseen; }

        void setG(NodeId id, double g) { g_[id] = g; }
        void setParent(NodeId id, NodeId parent) { parent_[id] = parent; }
        void setStatus(NodeId id, NodeStatus status) { status_[id] = status; }
        /// Sets g and parent and makes the node Open (ensure(id + 1) must have been called).
        void reach(NodeId id, double g, NodeId parent)
        {
            g_[id] = g;
            parent_[id] = parent;
            status_[id] = NodeStatus::Open;
        }

        void clear()
        {
            g_.clear();
            parent_.clear();
            status_.clear();
        }

      private:
        std::vector<double> g_;
        std::vector<NodeId> parent_;
        std::vector<NodeStatus> status_;
    };

    /// Node ids from the root to last, following parents (throws std::logic_error on a parent cycle).
    std::vector<NodeId> reconstructPath(const SearchRecords& records, NodeId last);
}  // namespace ompl_mgs
