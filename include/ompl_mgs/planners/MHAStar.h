#pragma once
// Multi-Heuristic A* (Aine, Swaminathan, Narayanan, Hwang and Likhachev, IJRR 2016), shared version, on a
// lattice: an anchor queue ordered by g + w1 h_0 with the admissible joint-distance heuristic, and one queue
// per inadmissible heuristic ordered by g + w1 h_i (default: the workspace BFS distance and the end-effector
// distance), taken in turn while their best key is within w2 times the anchor's, otherwise the anchor
// expands. All queues share g-values and parents; a state expanded by an inadmissible queue can still be
// expanded by the anchor, never twice by either. The path costs at most w1 * w2 times the optimum on the
// lattice (default 10 * 5 = 50, the paper's bound for every search-based planner). Parameters: those of
// LatticePlannerBase (docs/search_core.md), weight (w1), anchor_weight (w2), heuristics.

#include <ompl_mgs/planners/BestFirstPlanner.h>

#include <string>
#include <vector>

namespace ompl_mgs
{
    class MHAStar : public BestFirstPlanner
    {
      public:
        explicit MHAStar(const ompl::base::SpaceInformationPtr& si);

        /// w1: inflation of every heuristic (>= 1, default 10).
        void setWeight(double weight);
        double getWeight() const { return weight_; }
        /// w2: how far an inadmissible queue may lead the anchor (>= 1, default 5).
        void setAnchorWeight(double weight);
        double getAnchorWeight() const { return anchorWeight_; }
        /// The inadmissible heuristics, comma-separated: "bfs", "task", "bfs_joint", "task_joint" (default
        /// "bfs_joint,task_joint": bfs and task alone have a plateau for joint goals; 0 of 28 solved,
        /// docs/mgs.md).
        void setHeuristics(const std::string& names);
        std::string getHeuristics() const;

      protected:
        std::unique_ptr<SearchQueue> makeQueue(QueryHeuristics& heuristics) const override;
        std::vector<std::string> extraHeuristicNames() const override { return heuristics_; }

      private:
        double weight_ = 10.0;
        double anchorWeight_ = 5.0;
        std::vector<std::string> heuristics_{"bfs_joint", "task_joint"};
    };
}  // namespace ompl_mgs
