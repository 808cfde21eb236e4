#pragma once
// A pose goal for OMPL: "the point pointInLink of link L lies in a position region (sphere or box) around a
// target and L's orientation is within absolute axis tolerances of a target orientation" (MoveIt's position +
// orientation constraints). isSatisfied/distanceGoal come from forward kinematics; sampleGoal solves
// differential IK to the region's centre (and target orientation) from a deterministic sequence of seeds:
// the start configuration, then configurations drawn uniformly in the group's limits by std::mt19937(seed).
// Only valid states that satisfy the goal are handed out, distinct ones first, then repeated in order.
//
// Orientation error: the rotation vector of R_target^T R (in the target frame); each of its components must
// be within the tolerance of that axis (MoveIt's rotation-vector parameterisation).
// distanceGoal: the distance of the point outside the region (metres) plus the norm of the orientation
// components beyond their tolerances (radians); zero exactly when satisfied.

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl_mgs/robot/DifferentialIK.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scene/MotionPlanRequest.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct PoseGoalRegion
    {
        enum class Shape
        {
            Sphere,
            Box,
            Unconstrained  ///< any position (orientation-only goal)
        };
        std::string link;
        Eigen::Vector3d pointInLink{Eigen::Vector3d::Zero()};
        /// Pose of the position region in the planning frame (its centre is the target position).
        Eigen::Isometry3d regionPose{Eigen::Isometry3d::Identity()};
        Shape shape{Shape::Sphere};
        double radius{0.005};                                           ///< Sphere
        Eigen::Vector3d halfExtents{Eigen::Vector3d::Constant(0.005)};  ///< Box, in the region frame
        bool orientationConstrained{false};
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};  ///< target orientation of the link
        Eigen::Vector3d orientationTolerance{Eigen::Vector3d::Constant(0.01)};  ///< radians, per axis
    };

    struct PoseGoalOptions
    {
        unsigned int maxSamples{10};    ///< distinct goal states handed out at most
        unsigned int maxAttempts{100};  ///< IK seeds tried in all
        std::uint32_t seed{1};
        DifferentialIKOptions ik;
    };

    class PoseGoal : public ompl::base::GoalSampleableRegion
    {
      public:
        /// start: the first IK seed (a state of si's space). mapping gives the joints outside the group.
        /// Throws InputError for an unknown link or a degenerate region.
        PoseGoal(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const RobotModel> model,
                 const PlanningGroup& group, GroupStateMapping mapping, PoseGoalRegion region,
                 const ompl::base::State* start, PoseGoalOptions options = PoseGoalOptions());
        ~PoseGoal() override;

        bool isSatisfied(const ompl::base::State* st) const override;
        bool isSatisfied(const ompl::base::State* st, double* distance) const override;
        double distanceGoal(const ompl::base::State* st) const override;
        void sampleGoal(ompl::base::State* st) const override;
        /// 0 when no seed gave a valid goal state (then the goal cannot be sampled), else options.maxSamples.
        unsigned int maxSampleCount() const override;

        const PoseGoalRegion& region() const { return region_; }
        Eigen::Vector3d targetPosition() const { return region_.regionPose.translation(); }
        /// Goal states found so far (in the order found).
        std::size_t samplesFound() const;

        /// The region of a MoveIt pose goal (first position constraint's first primitive: sphere or box;
        /// orientation constraint on the same link). Frames: "" or the robot's root link are the planning
        /// frame; another robot link is placed by forward kinematics at startPositions. where names the field
        /// in errors. Throws InputError.
        static PoseGoalRegion regionFromConstraints(const GoalConstraints& goal, const RobotModel& model,
                                                    const std::vector<double>& startPositions,
                                                    const std::string& where);

      private:
        /// Runs IK from the next seeds until one more goal state is found or the attempts run out.
        bool findNext() const;
        double positionExcess(const Eigen::Vector3d& p) const;
        double orientationExcess(const Eigen::Matrix3d& rotation) const;
        double excess(const ompl::base::State* st) const;

        std::shared_ptr<const RobotModel> model_;
        PlanningGroup group_;
        GroupStateMapping mapping_;
        PoseGoalRegion region_;
        PoseGoalOptions options_;
        int link_;
        std::vector<double> startPositions_;

        mutable std::mutex mutex_;  // sampleGoal and distanceGoal share the scratch below
        mutable std::mt19937 rng_;
        mutable DifferentialIK ik_;
        mutable std::vector<double> scratch_;
        mutable std::vector<Eigen::Isometry3d> linkPoses_;
        mutable std::vector<std::vector<double>> found_;  // full positions of the goal states found
        mutable unsigned int attempts_{0};
        mutable std::size_t next_{0};
        ompl::base::State* work_;
    };

    /// For ProblemContext::makeProblemDefinition: builds a PoseGoal for request goal goalIndex, seeded by the
    /// context's start state.
    ProblemContext::PoseGoalFactory makePoseGoalFactory(PoseGoalOptions options = PoseGoalOptions());
}  // namespace ompl_mgs
