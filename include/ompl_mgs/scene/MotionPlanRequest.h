#pragma once
// A MoveIt motion plan request as read from YAML: group, start state and goal constraints.
// A goal is either joint constraints (a joint-space goal) or position + orientation constraints on a link
// (a pose goal); GoalConstraints::isJointGoal / isPoseGoal tell which.

#include <ompl_mgs/scene/JointState.h>
#include <ompl_mgs/scene/Pose.h>
#include <ompl_mgs/scene/SolidPrimitive.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct JointConstraint
    {
        std::string jointName;
        double position{0.0};
        double toleranceAbove{0.0};
        double toleranceBelow{0.0};
        double weight{1.0};

        bool operator==(const JointConstraint& o) const
        {
            return jointName == o.jointName && position == o.position && toleranceAbove == o.toleranceAbove &&
                   toleranceBelow == o.toleranceBelow && weight == o.weight;
        }
    };

    /// The point linkName + targetPointOffset (in the link frame) must lie inside the region.
    struct PositionConstraint
    {
        std::string frameId;  ///< header.frame_id; empty means the planning frame
        std::string linkName;
        Eigen::Vector3d targetPointOffset{Eigen::Vector3d::Zero()};
        std::vector<SolidPrimitive> regionPrimitives;
        std::vector<Pose> regionPoses;  ///< one per primitive
        double weight{1.0};

        bool operator==(const PositionConstraint& o) const
        {
            return frameId == o.frameId && linkName == o.linkName &&
                   targetPointOffset == o.targetPointOffset && regionPrimitives == o.regionPrimitives &&
                   regionPoses == o.regionPoses && weight == o.weight;
        }
    };

    /// linkName's orientation must be within the absolute axis tolerances (radians) of orientation.
    struct OrientationConstraint
    {
        std::string frameId;
        std::string linkName;
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
        double absoluteXAxisTolerance{0.0};
        double absoluteYAxisTolerance{0.0};
        double absoluteZAxisTolerance{0.0};
        double weight{1.0};

        bool operator==(const OrientationConstraint& o) const
        {
            return frameId == o.frameId && linkName == o.linkName &&
                   orientation.coeffs() == o.orientation.coeffs() &&
                   absoluteXAxisTolerance == o.absoluteXAxisTolerance &&
                   absoluteYAxisTolerance == o.absoluteYAxisTolerance &&
                   absoluteZAxisTolerance == o.absoluteZAxisTolerance && weight == o.weight;
        }
    };

    /// One entry of goal_constraints (MoveIt's moveit_msgs/Constraints).
    struct GoalConstraints
    {
        std::string name;
        std::vector<JointConstraint> jointConstraints;
        std::vector<PositionConstraint> positionConstraints;
        std::vector<OrientationConstraint> orientationConstraints;

        bool isJointGoal() const
        {
            return !jointConstraints.empty() && positionConstraints.empty() && orientationConstraints.empty();
        }
        bool isPoseGoal() const
        {
            return jointConstraints.empty() &&
                   (!positionConstraints.empty() || !orientationConstraints.empty());
        }

        bool operator==(const GoalConstraints& o) const
        {
            return name == o.name && jointConstraints == o.jointConstraints &&
                   positionConstraints == o.positionConstraints &&
                   orientationConstraints == o.orientationConstraints;
        }
    };

    struct MotionPlanRequest
    {
        std::string groupName;
        /// Empty when the file has no start state (the scene's robot state is used then).
        JointState startState;
        std::vector<GoalConstraints> goals;
        double allowedPlanningTime{0.0};  ///< seconds; 0 when the file does not say
        std::string plannerId;
        int numPlanningAttempts{1};

        bool operator==(const MotionPlanRequest& o) const
        {
            return groupName == o.groupName && startState == o.startState && goals == o.goals &&
                   allowedPlanningTime == o.allowedPlanningTime && plannerId == o.plannerId &&
                   numPlanningAttempts == o.numPlanningAttempts;
        }
        bool operator!=(const MotionPlanRequest& o) const { return !(*this == o); }
    };
}  // namespace ompl_mgs
