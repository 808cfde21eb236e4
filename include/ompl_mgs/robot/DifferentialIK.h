#pragma once
// Differential inverse kinematics by damped least squares on RobotModel::jacobian, over the variables of one
// planning group (paper appendix "Root Selection": attractors are mapped to configurations this way, each
// seeded with the previous attractor's configuration).
//
// Each iteration: e = clamp(target - current) (position, plus the rotation vector of R_target R^T for a full
// pose), dq = J+ e + (I - J+ J) z over the group's columns, with the damped pseudo-inverse
// J+ = J^T (J J^T + damping^2 I)^-1 and z a small pull toward the middle of each joint's range (null-space
// limit avoidance); dq is scaled so no joint moves more than
// maxJointStep, then clamped into the joint limits. A joint sitting at a limit that the step would push
// further out is frozen for that iteration (its column zeroed, the step recomputed), so the others keep
// reducing the error instead of the step being eaten by the clamp. Deterministic: no randomness at all.

#include <ompl_mgs/robot/RobotModel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct DifferentialIKOptions
    {
        std::size_t maxIterations{300};
        double positionTolerance{1e-3};     ///< metres
        double orientationTolerance{1e-2};  ///< radians (full-pose solves only)
        double damping{0.1};                ///< lambda of the damped least squares
        double maxJointStep{0.2};           ///< largest change of one variable per iteration (rad or m)
        double maxPositionStep{0.1};  ///< task-space position error used per iteration is clamped to this
        double maxRotationStep{0.5};  ///< same for the rotation error (rad)
        /// Gain of the null-space motion toward the middle of each joint range (0 = none).
        double limitAvoidanceGain{0.3};
    };

    struct DifferentialIKResult
    {
        bool success{false};
        double positionError{0.0};     ///< metres, at the returned positions
        double orientationError{0.0};  ///< radians (0 for position-only solves)
        std::size_t iterations{0};
    };

    class DifferentialIK
    {
      public:
        /// tipLink "" = the group's tip link; pointInTip is the controlled point in the tip link's frame.
        /// Throws InputError for an unknown link or a group without variables.
        DifferentialIK(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                       const std::string& tipLink = "",
                       const Eigen::Vector3d& pointInTip = Eigen::Vector3d::Zero(),
                       DifferentialIKOptions options = DifferentialIKOptions());

        /// Moves the controlled point to target (position only). positions: full robot positions
        /// (model->variableCount()), read as the seed and overwritten with the answer (group variables only;
        /// on failure they hold the best configuration found). No allocation.
        DifferentialIKResult solvePosition(const Eigen::Vector3d& target, double* positions);
        /// Full pose: the controlled point to target.translation(), the tip link's rotation to
        /// target.linear().
        DifferentialIKResult solvePose(const Eigen::Isometry3d& target, double* positions);

        /// World pose of the tip link with its translation moved to the controlled point. No allocation.
        Eigen::Isometry3d controlledPose(const double* positions);

        const DifferentialIKOptions& options() const { return options_; }
        void setOptions(const DifferentialIKOptions& options) { options_ = options; }
        const std::string& tipLink() const;
        const std::shared_ptr<const RobotModel>& model() const { return model_; }
        const std::vector<int>& variables() const { return variables_; }

      private:
        DifferentialIKResult solve(const Eigen::Isometry3d& target, bool withOrientation, double* positions);

        std::shared_ptr<const RobotModel> model_;
        std::vector<int> variables_;
        int tip_;
        Eigen::Vector3d pointInTip_;
        DifferentialIKOptions options_;
        // Scratch, sized once.
        std::vector<Eigen::Isometry3d> linkPoses_;
        Eigen::Matrix<double, 6, Eigen::Dynamic> fullJacobian_;
        Eigen::Matrix<double, 6, Eigen::Dynamic> groupJacobian_;
        Eigen::VectorXd step_;
        Eigen::VectorXd best_;
        Eigen::VectorXd centring_;
        std::vector<char> frozen_;
    };
}  // namespace ompl_mgs
