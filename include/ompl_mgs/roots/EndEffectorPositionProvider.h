#pragma once
// EndEffectorPositionProvider: state -> position of a point on the tip link of a planning group (FK), the
// lattice's TaskSpaceProvider (adaptive primitives, the task-space heuristics). No allocation per call; it
// keeps scratch buffers, so use one provider per thread.

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class EndEffectorPositionProvider : public TaskSpaceProvider
    {
      public:
        /// space: the group's state space (makeGroupStateSpace); tipLink "" = the group's tip link.
        /// Throws InputError for an unknown link.
        EndEffectorPositionProvider(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                                    GroupStateMapping mapping, ompl::base::StateSpacePtr space,
                                    const std::string& tipLink = "",
                                    const Eigen::Vector3d& pointInTip = Eigen::Vector3d::Zero());

        void endEffectorPosition(const ompl::base::State* state, double xyz[3]) const override;
        Eigen::Vector3d operator()(const ompl::base::State* state) const;
        /// Same from full robot positions.
        Eigen::Vector3d fromFull(const double* positions) const;

        const GroupStateMapping& mapping() const { return mapping_; }
        int tipLinkIndex() const { return tip_; }
        const Eigen::Vector3d& pointInTip() const { return pointInTip_; }

      private:
        std::shared_ptr<const RobotModel> model_;
        GroupStateMapping mapping_;
        ompl::base::StateSpacePtr space_;
        int tip_;
        Eigen::Vector3d pointInTip_;
        mutable std::vector<double> positions_;
        mutable std::vector<Eigen::Isometry3d> linkPoses_;
    };
}  // namespace ompl_mgs
