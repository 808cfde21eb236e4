#pragma once
// Retreat roots: the goal states, and for each the configuration reached by drawing the end effector straight
// back along its approach axis, as far as the way stays free (MGS's default root selection on a robot).
//
// A hand inside a cage window, a shelf or a bin must leave along that line; single-joint lattice steps follow
// it badly through centimetre gaps, and the goal's connect search (ordered by joint distance to the other
// frontiers) tends to pull the arm sideways into the walls. The retreat state, out in free space with the
// goal's posture, gives MGS a connect search where the anchor's workspace BFS order leads the hand anyway.
//
// Each walk moves the hand in `step` increments by differential IK on the full pose (orientation kept), each
// seeded with the previous answer; it stops at the first IK failure, invalid state or invalid motion between
// consecutive states. The root is the farthest state of the walk, at least minimumDistance out, whose
// straight joint-space motion from its source is valid (what a merge through it will check again).
// Deterministic. Optional: walks along the world's axes and from the start (measured worse: more roots dilute
// the search, docs/mgs.md "Retreat roots").

#include <ompl_mgs/robot/DifferentialIK.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/roots/RootSelector.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// Differential IK for a retreat: no null-space pull toward mid-range (it would swing the elbow while the
    /// hand should only slide back); millimetre tolerances (every state of the walk is checked).
    DifferentialIKOptions retreatIkOptions();

    struct RetreatRootSettings
    {
        /// Metres: the farthest retreat. 0.35 takes a hand out of the deepest goal of our cage (docs/mgs.md).
        double distance{0.35};
        double step{0.01};             ///< metres between the checked states of a walk
        double minimumDistance{0.04};  ///< shorter retreats give no root
        /// The approach axis in the tip link's frame (a Panda hand and a UR tool0 close along +z); the
        /// retreat goes along -axis.
        Eigen::Vector3d approachAxis{Eigen::Vector3d::UnitZ()};
        /// Also walk along the world's axes (+z, -x, +x, -y, +y).
        bool worldAxes{false};
        /// Also walk from the start.
        bool fromStart{false};
        DifferentialIKOptions ik{retreatIkOptions()};
    };

    /// One walk of the last selection (views, tests).
    struct RetreatRecord
    {
        bool fromStart{false};      ///< the start's walk (else a goal's)
        Eigen::Vector3d direction;  ///< world frame, unit
        double reached{0.0};        ///< metres walked before the first failure
        double used{0.0};           ///< metres out of the root handed out (0 = none)
    };

    class RetreatRootSelector : public RootSelector
    {
      public:
        /// mapping: between the group's states and full positions. tipLink "" = the group's tip. Throws
        /// InputError for an unknown link or bad settings.
        RetreatRootSelector(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                            GroupStateMapping mapping, RetreatRootSettings settings = RetreatRootSettings(),
                            const std::string& tipLink = "");

        std::string name() const override { return "retreat"; }
        /// The goal states (GoalRootSelector), then the goals' retreats, then (fromStart) the start's, never
        /// more than request.maxRoots; stops walking when request.ptc fires.
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;

        const std::vector<RetreatRecord>& records() const { return records_; }
        const RetreatRootSettings& settings() const { return settings_; }

      private:
        /// Walks from source (its tip pose: origin) along direction (world frame, unit); false when no root
        /// came of it.
        bool walk(const RootRequest& request, const ompl::base::State* source,
                  const Eigen::Isometry3d& origin, const Eigen::Vector3d& direction, RetreatRecord& record,
                  ompl::base::ScopedState<>& root);

        std::shared_ptr<const RobotModel> model_;
        GroupStateMapping mapping_;
        RetreatRootSettings settings_;
        DifferentialIK ik_;
        std::vector<RetreatRecord> records_;
    };
}  // namespace ompl_mgs
