#pragma once
// Full-pose inverse kinematics for drawing query configurations: damped least squares on the geometric
// Jacobian over the variables of one planning group, started from a seed, clamped into the joint limits.
// Generators call it from several seeds and keep the first answer the validity checker accepts.

#include <ompl_mgs/robot/RobotModel.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    class ScenarioInverseKinematics
    {
      public:
        struct Settings
        {
            int maxIterations{300};
            double positionTolerance{1e-4};     ///< metres
            double orientationTolerance{1e-3};  ///< radians
            double damping{0.05};
            double maxStep{0.2};  ///< largest joint-space step per iteration (Euclidean, group variables)
        };

        /// link: the link whose origin is placed at the target. Throws InputError for an unknown link.
        ScenarioInverseKinematics(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                                  const std::string& link);
        ScenarioInverseKinematics(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                                  const std::string& link, const Settings& settings);

        /// Moves the group's variables of positions (full robot positions, seed on entry) until link reaches
        /// target; true on convergence. Variables outside the group are not changed.
        bool solve(const Eigen::Isometry3d& target, std::vector<double>& positions) const;

        /// World pose of the link at full positions.
        Eigen::Isometry3d linkPose(const std::vector<double>& positions) const;

      private:
        std::shared_ptr<const RobotModel> model_;
        std::vector<int> variables_;
        int link_;
        Settings settings_;
    };
}  // namespace ompl_mgs
