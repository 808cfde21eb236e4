#pragma once
// One MGS sub-graph G_i over the query's LatticeGraph (paper, Section IV-A): its records (g, parent, status),
// its queue (the anchor: OPEN by f and FOCAL by h-hat; a connect search: OPEN by h_connect), the KD-tree of
// its frontier (its OPEN states, for the other sub-graphs' TryToConnect and h_connect), its lazy-edge offers,
// its stored edges and
// the list of its members in the order they joined (every walk over a sub-graph uses that order).
// Every status change goes through open()/close() so that records, queue and frontier always agree.

#include <ompl_mgs/mgs/detail/FrontierIndex.h>
#include <ompl_mgs/mgs/detail/SubGraphEdges.h>
#include <ompl_mgs/search/EdgeOffers.h>
#include <ompl_mgs/search/FocalQueue.h>
#include <ompl_mgs/search/OpenList.h>
#include <ompl_mgs/search/SearchRecords.h>

#include <vector>

namespace ompl_mgs
{
    class SubGraph
    {
      public:
        /// focalOrders: FOCAL's orders of the anchor (QueryHeuristics::focalCount()); 1 for connect searches.
        SubGraph(unsigned int id, bool anchor, NodeId root, const MgsStateMetric& metric, double epsilon,
                 std::size_t focalOrders = 1);

        unsigned int id() const { return id_; }
        bool isAnchor() const { return anchor_; }
        NodeId root() const { return root_; }
        /// False once merged into another sub-graph.
        bool active() const { return active_; }

        bool contains(NodeId id) const { return records_.status(id) != NodeStatus::Unseen; }
        NodeStatus status(NodeId id) const { return records_.status(id); }
        double g(NodeId id) const { return records_.g(id); }
        NodeId parent(NodeId id) const { return records_.parent(id); }
        const SearchRecords& records() const { return records_; }
        const std::vector<NodeId>& members() const { return members_; }

        /// Sets g and parent, making id a member if it was not (its status is left to open()/close()).
        void setCost(NodeId id, double g, NodeId parent);

        /// Makes id Open and queues it (anchor: f and the focal keys of every order; connect: key, focalKeys
        /// ignored, may be null). values are its continuous values, for the frontier.
        void open(NodeId id, double key, const double* focalKeys, const double* values);
        /// Makes id Closed and takes it out of the queue and the frontier.
        void close(NodeId id);
        /// Takes id out of the queue and the frontier, leaving it Open (lazy edges: no parent left).
        void dequeue(NodeId id);

        bool queueEmpty() const { return anchor_ ? focal_.empty() : open_.empty(); }
        bool queued(NodeId id) const { return anchor_ ? focal_.contains(id) : open_.contains(id); }
        std::size_t queueSize() const { return anchor_ ? focal_.size() : open_.size(); }
        /// Takes the best state out of the queue (it stays Open until close()).
        NodeId pop() { return anchor_ ? focal_.pop() : open_.pop(); }
        FocalQueue& focal() { return focal_; }
        const FocalQueue& focal() const { return focal_; }
        OpenList& open() { return open_; }
        const OpenList& open() const { return open_; }

        const FrontierIndex& frontier() const { return frontier_; }
        /// The frontier is kept only while other sub-graphs can ask for it; dropping it frees the tree.
        void setTracksFrontier(bool track, const double* allValues, unsigned int dimension);
        bool tracksFrontier() const { return tracksFrontier_; }
        /// Whether id is in this sub-graph's frontier index now.
        bool inFrontier(NodeId id) const
        {
            return id < frontierSlot_.size() && frontierSlot_[id] != FrontierIndex::NO_SLOT;
        }

        SubGraphEdges& edges() { return edges_; }
        const SubGraphEdges& edges() const { return edges_; }
        /// Offers made to this sub-graph's states (lazy edges).
        EdgeOffers& offers() { return offers_; }
        const EdgeOffers& offers() const { return offers_; }

        std::size_t expansions{0};
        /// Time spent updating the frontier index (MGS bookkeeping, reported apart from expansion time).
        double frontierSeconds{0.0};

        /// After a merge into another sub-graph: frees everything and marks the sub-graph inactive.
        void deactivate();

      private:
        void ensure(NodeId id);

        unsigned int id_;
        bool anchor_;
        NodeId root_;
        bool active_{true};
        SearchRecords records_;
        FocalQueue focal_;
        OpenList open_;
        FrontierIndex frontier_;
        bool tracksFrontier_{true};
        std::vector<FrontierIndex::Slot> frontierSlot_;
        SubGraphEdges edges_;
        EdgeOffers offers_;
        std::vector<NodeId> members_;
    };
}  // namespace ompl_mgs
