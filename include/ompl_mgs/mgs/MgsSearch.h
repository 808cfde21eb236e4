#pragma once
// Multi-Graph Search (Mishani and Likhachev; paper Algorithm 1 and Algorithm 3) over the query's
// LatticeGraph: an anchor focal search from the start and connect searches from roots, all over the graph's
// one NodeTable; the graph generates successors and keeps node and edge verdicts, each sub-graph its own
// records and queue. Each iteration expands one anchor state and then one state per connect search; after
// every expansion TryToConnect checks the straight motion to the nearest frontier state of each other
// sub-graph and merges on success (MergeSubGraphs: BFS over the absorbed graph's stored edges, g recomputed
// from the receiver). Solutions come from the anchor only, so the focal bound holds (Theorem 1). OMPL-free
// apart from the state types and the termination condition: the planner (planners/MGS) owns problem handling.
// The choices the paper leaves open (edge costs, merges, stale keys, lazy edges) are in docs/mgs.md.

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl_mgs/mgs/MgsSettings.h>
#include <ompl_mgs/mgs/MgsStats.h>
#include <ompl_mgs/mgs/detail/MgsStateMetric.h>
#include <ompl_mgs/mgs/detail/SubGraph.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/QueryHeuristics.h>
#include <ompl_mgs/search/SearchOutcome.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    class MgsSearch
    {
      public:
        /// graph: reset with the query's start and goals; heuristics: the query's (h orders OPEN, h-hat
        /// FOCAL). Both must outlive the search.
        MgsSearch(LatticeGraph& graph, QueryHeuristics& heuristics, const MgsSettings& settings);
        ~MgsSearch();
        MgsSearch(const MgsSearch&) = delete;
        MgsSearch& operator=(const MgsSearch&) = delete;

        /// Starts the search from the graph's start; it ends on the graph's goal nodes and, when goal is not
        /// null, on any expanded anchor state satisfying it. Roots beyond m - 1, duplicates, invalid ones and
        /// the start itself are skipped.
        void begin(const ompl::base::Goal* goal, const std::vector<const ompl::base::State*>& roots);

        /// Runs until an outcome; a later call continues the same search (after Solved it returns Solved).
        /// A merge of a large sub-graph can take seconds: the termination condition is looked at during
        /// merges too, and one stopped half-way leaves the search interrupted() for good (Timeout from then
        /// on).
        SearchOutcome run(const ompl::base::PlannerTerminationCondition& ptc);
        /// True when run() stopped inside a merge: the search cannot continue; begin a new one.
        bool interrupted() const { return interrupted_; }

        bool solved() const { return solutionGoal_ != INVALID_NODE; }
        /// Node ids from the start to the goal state reached (empty when not solved).
        std::vector<NodeId> solutionPath() const;
        /// Sum of the edge costs along solutionPath().
        double solutionCost() const;
        const LatticeGraph& graph() const { return graph_; }
        const NodeTable& nodes() const { return graph_.nodes(); }
        const MgsStats& stats() const;
        std::size_t subgraphCount() const { return graphs_.size(); }
        std::size_t activeSubgraphs() const;
        const SubGraph& subgraph(std::size_t i) const { return *graphs_[i]; }
        /// Cost of the edge from the anchor parent of id to id (as used for g).
        double anchorEdgeCost(NodeId id) const
        {
            return id < anchorEdgeCost_.size() ? anchorEdgeCost_[id] : 0.0;
        }
        /// Expansions of one state over all sub-graphs (Theorem 2 tests).
        unsigned int expansionCount(NodeId id) const
        {
            return id < expansionCount_.size() ? expansionCount_[id] : 0;
        }
        /// (node, sub-graph id) of every expansion, when MgsSettings::logExpansions.
        const std::vector<std::pair<NodeId, unsigned int>>& expansionLog() const { return expansionLog_; }
        NodeId startNode() const { return start_; }
        const std::vector<NodeId>& goalNodes() const { return graph_.goalNodes(); }

      private:
        /// run()'s loop: one anchor expansion, then one per connect search, until an outcome.
        /// The anchor's next state: a goal state in FOCAL if there is one, else FOCAL's best.
        NodeId popAnchor(SubGraph& anchor);
        SearchOutcome search(const ompl::base::PlannerTerminationCondition& ptc);

        struct Connection
        {
            unsigned int graph;
            NodeId node;
            double cost;
        };

        struct Tree;  // a sub-graph as the Tree of search/LazyEdgeChecks.h
        /// Makes the per-node arrays cover id (nodes are created by the graph).
        void track(NodeId id);
        double bookkeepingClock() const;
        double connectKey(const SubGraph& graph, NodeId id);
        /// connectKey, or with lazy keys a lower bound from the parent's key.
        double lazyConnectKey(const SubGraph& graph, NodeId id);
        void enqueue(SubGraph& graph, NodeId id);
        void relax(SubGraph& graph, NodeId from, NodeId to, double cost);
        void closeNode(SubGraph& graph, NodeId id);
        void expand(SubGraph& graph, NodeId id);
        NodeId popConnect(SubGraph& graph);
        /// One expansion step of Algorithm 1 (TryToConnect, merges, closed-elsewhere merge or expansion).
        void step(SubGraph& graph, NodeId id);
        void tryToConnect(const SubGraph& graph, NodeId id, std::vector<Connection>& out);
        std::pair<SubGraph*, SubGraph*> chooseMergingOrder(SubGraph& a, SubGraph& b);
        void merge(SubGraph& receiver, SubGraph& absorbed, NodeId mergePoint);
        /// Appends a connect sub-graph rooted at root (not yet queued), with the next id.
        SubGraph& pushConnectGraph(NodeId root);
        /// A new connect search rooted at root (a goal a merge left behind), queued; false when the ids ran
        /// out.
        bool addConnectSearch(NodeId root);
        void addState(SubGraph& receiver, const SubGraph& absorbed, NodeId id, double g, NodeId parent,
                      double edgeCost);
        void updateFrontierTracking();
        bool lazyIn(const SubGraph& graph) const
        {
            return settings_.lazyEdges && (graph.isAnchor() || settings_.lazyConnect);
        }
        /// Lazy: checks id's parent edge once; on failure re-parents (requeued) or drops it, false.
        bool checkParent(SubGraph& graph, NodeId id);
        /// Checks parent edges of id until one is valid (true) or no offer is left (false, id dropped).
        bool settle(SubGraph& graph, NodeId id);
        void reparent(SubGraph& graph, NodeId id);
        bool verifyAnchorPath(SubGraph& anchor, NodeId goal);
        bool goalSatisfied(NodeId id) const;

        LatticeGraph& graph_;
        QueryHeuristics& heuristics_;
        MgsSettings settings_;
        MgsStateMetric metric_;
        unsigned int dimension_;

        std::vector<std::uint64_t> closedIn_;  // bit i: Closed in sub-graph i
        std::vector<std::uint8_t> expansionCount_;
        std::vector<std::uint8_t> anchorExpanded_;
        std::vector<double> anchorEdgeCost_;
        // Per state: the frontier state (of another sub-graph) nearest to it when its connect key was last
        // computed, a starting bound for the next such query (connectKey).
        std::vector<NodeId> nearestFrontierHint_;
        // Per state: the h_connect key its last nearest-frontier query gave (lazy keys bound children by it).
        std::vector<double> exactKey_;
        std::vector<std::unique_ptr<SubGraph>> graphs_;
        std::vector<double> rootStartDistance_;  // per sub-graph: h(root, start) for ChooseMergingOrder

        const ompl::base::Goal* goal_{nullptr};
        NodeId start_{INVALID_NODE};
        NodeId solutionGoal_{INVALID_NODE};
        double keySeconds_{0.0};
        double retiredFrontierSeconds_{0.0};

        mutable MgsStats stats_;
        /// The termination condition of the run() in progress (null outside it), for merge().
        const ompl::base::PlannerTerminationCondition* ptc_{nullptr};
        bool interrupted_{false};
        std::vector<std::pair<NodeId, unsigned int>> expansionLog_;

        std::vector<Connection> connections_;
        std::vector<const FrontierIndex*> frontierScratch_;
    };
}  // namespace ompl_mgs
