#pragma once
// Focal search (Pearl and Kim 1982) on a lattice: OPEN ordered by f = g + h with an admissible h, FOCAL
// holding exactly the OPEN states with f <= epsilon * f_min, expanded in order of a second heuristic
// (end-effector distance with a TaskSpaceProvider, otherwise h itself). Closed states are re-opened when
// their g improves (parameter reopen, default on), as the epsilon bound requires with an inconsistent
// focal order. Parameters: those of LatticePlannerBase, and epsilon (>= 1, default 50 as the paper's
// baselines).

#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/search/FocalQueue.h>

namespace ompl_mgs
{
    class FocalSearch : public LatticePlannerBase
    {
      public:
        explicit FocalSearch(const ompl::base::SpaceInformationPtr& si);

        void setEpsilon(double epsilon);
        double getEpsilon() const { return queue_.epsilon(); }

      protected:
        void pushOpen(NodeId id) override;
        bool openEmpty() const override { return queue_.empty(); }
        NodeId popBest() override { return queue_.pop(); }
        void clearOpen() override { queue_.clear(); }

      private:
        FocalQueue queue_{50.0};
    };
}  // namespace ompl_mgs
