#pragma once
// Link poses of a query's robot for group states and full positions (the view module's own scratch, so that
// thousands of search states cost no allocation each). Internal to the view module.

#include <ompl/base/State.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <Eigen/Geometry>
#include <vector>

namespace ompl_mgs
{
    class ViewKinematics
    {
      public:
        /// Joints outside the group stay at the query's start positions.
        explicit ViewKinematics(const ProblemContext& context)
            : context_(context),
              mapping_(context.robot, context.group, context.startPositions),
              positions_(context.robot->variableCount()),
              poses_(context.robot->linkCount())
        {
        }

        /// Every link's pose in the planning frame at a state of the group's space.
        const std::vector<Eigen::Isometry3d>& poses(const ompl::base::State* state)
        {
            mapping_.toFull(*context_.space, state, positions_.data());
            context_.robot->forwardKinematics(positions_.data(), poses_.data());
            return poses_;
        }

        /// The same at full robot positions.
        const std::vector<Eigen::Isometry3d>& posesOfFull(const std::vector<double>& positions)
        {
            context_.robot->forwardKinematics(positions.data(), poses_.data());
            return poses_;
        }

        Eigen::Vector3d linkPosition(const ompl::base::State* state, int link)
        {
            return poses(state)[static_cast<std::size_t>(link)].translation();
        }

      private:
        const ProblemContext& context_;
        GroupStateMapping mapping_;
        std::vector<double> positions_;
        std::vector<Eigen::Isometry3d> poses_;
    };
}  // namespace ompl_mgs
