#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioInverseKinematics.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    ScenarioInverseKinematics::ScenarioInverseKinematics(std::shared_ptr<const RobotModel> model,
                                                         const PlanningGroup& group, const std::string& link)
        : ScenarioInverseKinematics(std::move(model), group, link, Settings())
    {
    }

    ScenarioInverseKinematics::ScenarioInverseKinematics(std::shared_ptr<const RobotModel> model,
                                                         const PlanningGroup& group, const std::string& link,
                                                         const Settings& settings)
        : model_(std::move(model)),
          variables_(group.variables),
          link_(model_->linkIndex(link)),
          settings_(settings)
    {
        if (link_ < 0)
            throw InputError("scenario robot " + model_->name(), "unknown end-effector link '" + link + "'");
    }

    Eigen::Isometry3d ScenarioInverseKinematics::linkPose(const std::vector<double>& positions) const
    {
        std::vector<Eigen::Isometry3d> poses(model_->linkCount());
        model_->forwardKinematics(positions.data(), poses.data());
        return poses[static_cast<std::size_t>(link_)];
    }

    bool ScenarioInverseKinematics::solve(const Eigen::Isometry3d& target,
                                          std::vector<double>& positions) const
    {
        const std::size_t n = variables_.size();
        std::vector<Eigen::Isometry3d> poses(model_->linkCount());
        Eigen::Matrix<double, 6, Eigen::Dynamic> full(6, model_->variableCount());
        Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
        const double lambda2 = settings_.damping * settings_.damping;
        for (int iteration = 0; iteration < settings_.maxIterations; ++iteration)
        {
            model_->forwardKinematics(positions.data(), poses.data());
            const Eigen::Isometry3d& current = poses[static_cast<std::size_t>(link_)];
            Eigen::Matrix<double, 6, 1> error;
            error.head<3>() = target.translation() - current.translation();
            const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
            error.tail<3>() = rotation.angle() * rotation.axis();
            if (error.head<3>().norm() < settings_.positionTolerance &&
                error.tail<3>().norm() < settings_.orientationTolerance)
                return true;

            model_->jacobian(positions.data(), static_cast<std::size_t>(link_), Eigen::Vector3d::Zero(),
                             full);
            for (std::size_t j = 0; j < n; ++j)
                J.col(static_cast<Eigen::Index>(j)) = full.col(variables_[j]);
            const Eigen::Matrix<double, 6, 6> JJt =
                J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
            Eigen::VectorXd step = J.transpose() * JJt.ldlt().solve(error);
            const double norm = step.norm();
            if (norm > settings_.maxStep)
                step *= settings_.maxStep / norm;
            for (std::size_t j = 0; j < n; ++j)
            {
                const std::size_t v = static_cast<std::size_t>(variables_[j]);
                double value = positions[v] + step(static_cast<Eigen::Index>(j));
                if (model_->variableBounded(v))
                    value = std::clamp(value, model_->variableLower(v), model_->variableUpper(v));
                else
                    value = std::remainder(value, 2.0 * M_PI);
                positions[v] = value;
            }
        }
        return false;
    }
}  // namespace ompl_mgs
