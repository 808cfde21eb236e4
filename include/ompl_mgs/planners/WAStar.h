#pragma once
// Weighted A* (Pohl 1970) on a lattice over an OMPL state space: OPEN ordered by g + weight * h.
// With a consistent h (the default joint-distance heuristic) the path found costs at most weight times the
// lattice optimum, without re-opening closed states; weight = 1 gives an optimal path on the lattice.
// Parameters: those of LatticePlannerBase, and weight (>= 1, default 10).

#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/search/OpenList.h>

namespace ompl_mgs
{
    class WAStar : public LatticePlannerBase
    {
      public:
        explicit WAStar(const ompl::base::SpaceInformationPtr& si);

        void setWeight(double weight);
        double getWeight() const { return weight_; }

      protected:
        void pushOpen(NodeId id) override;
        bool openEmpty() const override { return open_.empty(); }
        NodeId popBest() override { return open_.pop(); }
        void clearOpen() override { open_.clear(); }

      private:
        double weight_ = 10.0;
        OpenList open_;
    };
}  // namespace ompl_mgs
