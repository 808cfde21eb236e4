#pragma once
// Focal search (Pearl and Kim 1982) on a lattice: OPEN ordered by f = g + h with an admissible h, FOCAL
// holding exactly the OPEN states with f <= epsilon * f_min, expanded in order of a second heuristic
// (focal_heuristic; default the end-effector distance with a TaskSpaceProvider, otherwise h itself). Closed
// states are re-opened when their g improves (reopen, default on), as the epsilon bound requires with an
// inconsistent focal order. It is MGS with one sub-graph. Parameters: those of LatticePlannerBase
// (docs/search_core.md), epsilon and focal_heuristic.

#include <ompl_mgs/planners/BestFirstPlanner.h>

#include <string>

namespace ompl_mgs
{
    class FocalSearch : public BestFirstPlanner
    {
      public:
        explicit FocalSearch(const ompl::base::SpaceInformationPtr& si);

        /// Suboptimality bound (>= 1, default 50 as the paper's baselines).
        void setEpsilon(double epsilon);
        double getEpsilon() const { return epsilon_; }
        /// FOCAL's order: "task" (default), "task_joint" or "joint" (search/FocalHeuristic.h).
        void setFocalHeuristic(const std::string& name);
        const std::string& getFocalHeuristic() const { return focalHeuristic_; }

      protected:
        std::unique_ptr<SearchQueue> makeQueue(QueryHeuristics& heuristics) const override;
        std::string focalHeuristicName() const override { return focalHeuristic_; }

      private:
        double epsilon_ = 50.0;
        std::string focalHeuristic_ = "task";
    };
}  // namespace ompl_mgs
