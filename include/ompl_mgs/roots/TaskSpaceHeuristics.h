#pragma once
// Task-space quantities of a planning group's states, for the planners' heuristics:
//  - EndEffectorPositionProvider: state -> position of a point on the tip link (FK); also the lattice's
//    TaskSpaceProvider (adaptive primitives) and the search core's TaskSpaceHeuristic input.
//  - EndEffectorDistanceHeuristic: Euclidean distance of that point to the goal position (FOCAL's h-hat).
//  - WorkspaceDistanceHeuristic: the BFS workspace distance of that point (Algorithm 2's depths).
// None allocates per call. The provider keeps scratch buffers: use one provider per thread.

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/roots/WorkspaceDistanceField.h>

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

    class EndEffectorDistanceHeuristic
    {
      public:
        EndEffectorDistanceHeuristic(std::shared_ptr<const EndEffectorPositionProvider> provider,
                                     const Eigen::Vector3d& goalPosition)
            : provider_(std::move(provider)), goal_(goalPosition)
        {
        }
        double operator()(const ompl::base::State* state) const { return ((*provider_)(state)-goal_).norm(); }
        const Eigen::Vector3d& goalPosition() const { return goal_; }

      private:
        std::shared_ptr<const EndEffectorPositionProvider> provider_;
        Eigen::Vector3d goal_;
    };

    class WorkspaceDistanceHeuristic
    {
      public:
        WorkspaceDistanceHeuristic(std::shared_ptr<const EndEffectorPositionProvider> provider,
                                   std::shared_ptr<const WorkspaceDistanceField> field)
            : provider_(std::move(provider)), field_(std::move(field))
        {
        }
        double operator()(const ompl::base::State* state) const
        {
            return field_->distance((*provider_)(state));
        }

      private:
        std::shared_ptr<const EndEffectorPositionProvider> provider_;
        std::shared_ptr<const WorkspaceDistanceField> field_;
    };
}  // namespace ompl_mgs
