#pragma once
// Weighted A* (Pohl 1970) on a lattice over an OMPL state space: OPEN ordered by g + weight * h. With a
// consistent h (the default joint-distance heuristic) the path found costs at most weight times the lattice
// optimum, without re-opening closed states; weight = 1 gives an optimal path on the lattice.
// Parameters: those of LatticePlannerBase (docs/search_core.md), and weight.

#include <ompl_mgs/planners/BestFirstPlanner.h>

namespace ompl_mgs
{
    class WAStar : public BestFirstPlanner
    {
      public:
        explicit WAStar(const ompl::base::SpaceInformationPtr& si);

        /// Inflation of h (>= 1, default 10).
        void setWeight(double weight);
        double getWeight() const { return weight_; }

      protected:
        std::unique_ptr<SearchQueue> makeQueue(QueryHeuristics& heuristics) const override;

      private:
        double weight_ = 10.0;
    };
}  // namespace ompl_mgs
