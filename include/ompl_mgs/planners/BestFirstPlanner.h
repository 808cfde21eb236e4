#pragma once
// The lattice planners that are one best-first search (ompl_mgs::BestFirstSearch) with a queue policy:
// WAStar and FocalSearch. solve() starts the query on the first call and continues it on later calls;
// planner data: every reached node, parent edges with their costs, and the search's counters.

#include <ompl_mgs/planners/LatticePlannerBase.h>

#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class BestFirstSearch;
    class SearchQueue;

    class BestFirstPlanner : public LatticePlannerBase
    {
      public:
        BestFirstPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name);
        ~BestFirstPlanner() override;

        void clear() override;
        using ompl::base::Planner::solve;  // keep solve(seconds) visible
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /// The current search (null before the first solve() or after clear()).
        const BestFirstSearch* search() const { return search_.get(); }
        std::uint64_t expansions() const;
        /// Edges found invalid when checked lazily.
        std::uint64_t lazyInvalidEdges() const;
        /// Record the expanded states in order (search()->expansionLog()).
        void setLogExpansions(bool log) { logExpansions_ = log; }

      protected:
        /// The queue of this planner for the query's heuristics.
        virtual std::unique_ptr<SearchQueue> makeQueue(QueryHeuristics& heuristics) const = 0;
        /// FOCAL's order (a focal_heuristic name) for the query's heuristics.
        virtual std::string focalHeuristicName() const { return "task"; }
        /// More heuristics the queue needs (QueryHeuristics::hExtra), e.g. MHA*'s.
        virtual std::vector<std::string> extraHeuristicNames() const { return {}; }

      private:
        std::unique_ptr<SearchQueue> queue_;
        std::unique_ptr<BestFirstSearch> search_;
        bool logExpansions_ = false;
    };
}  // namespace ompl_mgs
