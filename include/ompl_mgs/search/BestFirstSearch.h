#pragma once
// One best-first search over a LatticeGraph, with the queue as a policy (SearchQueue): weighted A*, focal
// search. Pops the queue's choice, checks its parent edge when edges are lazy, ends on a goal (after checking
// the path's edges), otherwise expands it: each valid successor is relaxed, through a motion check now
// (eager) or as an offer whose edge is checked when the successor is popped (lazy). Goals: the graph's exact
// goals (connected straight from within the graph's goal threshold) and, for a goal region, any expanded
// state that satisfies it. A later run() continues the same search.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl_mgs/search/EdgeOffers.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/SearchOutcome.h>
#include <ompl_mgs/search/SearchQueue.h>
#include <ompl_mgs/search/SearchRecords.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    struct BestFirstSettings
    {
        /// Check a successor's edge when it is popped, not when it is generated.
        bool lazyEdges = true;
        /// Re-open closed states reached again with a smaller g (focal search's bound needs it).
        bool reopen = false;
        /// Stop after this many expansions (0 = no limit): a budget that gives the same answer on any
        /// machine.
        std::uint64_t maxExpansions = 0;
        /// Record the expanded states in order (figures, the plan viewer).
        bool logExpansions = false;
    };

    class BestFirstSearch
    {
      public:
        /// region: also end on any expanded state it is satisfied by (null: the graph's exact goals only).
        BestFirstSearch(LatticeGraph& graph, SearchQueue& queue, const ompl::base::GoalRegion* region,
                        BestFirstSettings settings);

        /// Starts at the graph's start node.
        void begin();
        SearchOutcome run(const ompl::base::PlannerTerminationCondition& ptc);

        NodeId solution() const { return solution_; }
        const SearchRecords& records() const { return records_; }
        std::uint64_t expansions() const { return expansions_; }
        std::uint64_t lazyInvalidEdges() const { return lazyInvalid_; }
        /// The expanded states in order (with BestFirstSettings::logExpansions).
        const std::vector<NodeId>& expansionLog() const { return expansionLog_; }

        // The Tree of LazyEdgeChecks.h.
        double g(NodeId id) const { return records_.g(id); }
        NodeId parent(NodeId id) const { return records_.parent(id); }
        void reparent(NodeId id);
        void requeue(NodeId id);

      private:
        bool isGoal(NodeId id) const;
        /// Relaxes every successor of u; false when ptc interrupted (u is queued again).
        bool expand(NodeId u, const ompl::base::PlannerTerminationCondition& ptc);
        void push(NodeId id) { queue_.push(id, records_.g(id)); }

        LatticeGraph& graph_;
        SearchQueue& queue_;
        const ompl::base::GoalRegion* region_;
        BestFirstSettings settings_;
        SearchRecords records_;
        EdgeOffers offers_;
        NodeId solution_ = INVALID_NODE;
        std::atomic<std::uint64_t> expansions_{0};  // read by a progress property from another thread
        std::uint64_t lazyInvalid_ = 0;
        std::vector<NodeId> expansionLog_;
    };
}  // namespace ompl_mgs
