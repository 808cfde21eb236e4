#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/DifferentialIK.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /// step = J+ e + (I - J+ J) z with the damped pseudo-inverse J+ = J^T (J J^T + lambda^2 I)^-1.
    /// Rows is 3 or 6, so the only matrix factorised is a fixed-size one: no allocation.
    template <int Rows, typename JacobianType, typename ErrorType>
    void dampedStep(const JacobianType& J, const ErrorType& error, double lambda2, const Eigen::VectorXd& z,
                    Eigen::VectorXd& step)
    {
        const Eigen::Matrix<double, Rows, Rows> JJt =
            J * J.transpose() + lambda2 * Eigen::Matrix<double, Rows, Rows>::Identity();
        const Eigen::LDLT<Eigen::Matrix<double, Rows, Rows>> factor(JJt);
        const Eigen::Matrix<double, Rows, 1> Jz = J * z;
        const Eigen::Matrix<double, Rows, 1> y = factor.solve(Eigen::Matrix<double, Rows, 1>(error - Jz));
        step.noalias() = J.transpose() * y;
        step += z;
    }
}  // namespace

ompl_mgs::DifferentialIK::DifferentialIK(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                                         const std::string& tipLink, const Eigen::Vector3d& pointInTip,
                                         DifferentialIKOptions options)
    : model_(std::move(model)), variables_(group.variables), pointInTip_(pointInTip), options_(options)
{
    if (!model_)
        throw InputError("DifferentialIK", "robot model is null");
    if (variables_.empty())
        throw InputError("group '" + group.name + "'", "has no variables to solve for");
    const std::string& link = tipLink.empty() ? group.tipLink : tipLink;
    tip_ = model_->linkIndex(link);
    if (tip_ < 0)
        throw InputError("DifferentialIK: tip link",
                         "unknown link '" + link + "' of robot '" + model_->name() + "'");
    linkPoses_.resize(model_->linkCount());
    fullJacobian_.setZero(6, static_cast<Eigen::Index>(model_->variableCount()));
    groupJacobian_.setZero(6, static_cast<Eigen::Index>(variables_.size()));
    step_.setZero(static_cast<Eigen::Index>(variables_.size()));
    best_.setZero(static_cast<Eigen::Index>(variables_.size()));
    centring_.setZero(static_cast<Eigen::Index>(variables_.size()));
    frozen_.assign(variables_.size(), 0);
}

const std::string& ompl_mgs::DifferentialIK::tipLink() const
{
    return model_->linkName(static_cast<std::size_t>(tip_));
}

Eigen::Isometry3d ompl_mgs::DifferentialIK::controlledPose(const double* positions)
{
    model_->forwardKinematics(positions, linkPoses_.data());
    Eigen::Isometry3d pose = linkPoses_[static_cast<std::size_t>(tip_)];
    pose.translation() = pose * pointInTip_;
    return pose;
}

ompl_mgs::DifferentialIKResult ompl_mgs::DifferentialIK::solvePosition(const Eigen::Vector3d& target,
                                                                       double* positions)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = target;
    return solve(pose, false, positions);
}

ompl_mgs::DifferentialIKResult ompl_mgs::DifferentialIK::solvePose(const Eigen::Isometry3d& target,
                                                                   double* positions)
{
    return solve(target, true, positions);
}

ompl_mgs::DifferentialIKResult ompl_mgs::DifferentialIK::solve(const Eigen::Isometry3d& target,
                                                               bool withOrientation, double* positions)
{
    const std::size_t n = variables_.size();
    const int rows = withOrientation ? 6 : 3;
    const double lambda2 = options_.damping * options_.damping;
    DifferentialIKResult result;
    double bestScore = std::numeric_limits<double>::infinity();
    DifferentialIKResult bestResult;

    for (std::size_t iteration = 0;; ++iteration)
    {
        const Eigen::Isometry3d current = controlledPose(positions);
        Eigen::Matrix<double, 6, 1> error = Eigen::Matrix<double, 6, 1>::Zero();
        error.head<3>() = target.translation() - current.translation();
        result.positionError = error.head<3>().norm();
        result.orientationError = 0.0;
        if (withOrientation)
        {
            const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
            error.tail<3>() = rotation.angle() * rotation.axis();
            result.orientationError = std::abs(rotation.angle());
        }
        result.iterations = iteration;
        // Keep the best configuration seen, so a failure still returns the closest approach.
        const double score = result.positionError + result.orientationError;
        if (score < bestScore)
        {
            bestScore = score;
            bestResult = result;
            for (std::size_t i = 0; i < n; ++i)
                best_[static_cast<Eigen::Index>(i)] = positions[variables_[i]];
        }
        result.success = result.positionError <= options_.positionTolerance &&
                         (!withOrientation || result.orientationError <= options_.orientationTolerance);
        if (result.success || iteration >= options_.maxIterations)
            break;

        // Large errors are followed in bounded steps: the linearisation only holds nearby.
        const double positionNorm = error.head<3>().norm();
        if (positionNorm > options_.maxPositionStep)
            error.head<3>() *= options_.maxPositionStep / positionNorm;
        const double rotationNorm = error.tail<3>().norm();
        if (rotationNorm > options_.maxRotationStep)
            error.tail<3>() *= options_.maxRotationStep / rotationNorm;

        model_->jacobian(positions, static_cast<std::size_t>(tip_), pointInTip_, fullJacobian_);
        for (std::size_t i = 0; i < n; ++i)
            groupJacobian_.col(static_cast<Eigen::Index>(i)) =
                fullJacobian_.col(static_cast<Eigen::Index>(variables_[i]));
        std::fill(frozen_.begin(), frozen_.end(), 0);
        // At most n passes: each pass that changes anything freezes at least one more joint.
        for (std::size_t pass = 0; pass <= n; ++pass)
        {
            // Secondary task in the null space: drift toward the middle of the joint ranges, which keeps the
            // solver off the limits where the clamp would otherwise stall it. The damped projector leaks a
            // little of it into the task, so it fades with the error and cannot bias the converged answer.
            const double fade = std::min(1.0, error.head<3>().norm() / options_.maxPositionStep);
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::size_t v = static_cast<std::size_t>(variables_[i]);
                double z = 0.0;
                if (!frozen_[i] && model_->variableBounded(v))
                {
                    const double mid = 0.5 * (model_->variableLower(v) + model_->variableUpper(v));
                    const double halfRange = 0.5 * (model_->variableUpper(v) - model_->variableLower(v));
                    if (halfRange > 0.0)
                        z = fade * options_.limitAvoidanceGain * (mid - positions[v]) / halfRange;
                }
                centring_[static_cast<Eigen::Index>(i)] = z;
            }
            if (rows == 3)
                dampedStep<3>(groupJacobian_.topRows<3>(), error.head<3>(), lambda2, centring_, step_);
            else
                dampedStep<6>(groupJacobian_, error, lambda2, centring_, step_);
            bool newlyFrozen = false;
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::size_t v = static_cast<std::size_t>(variables_[i]);
                if (frozen_[i] || !model_->variableBounded(v))
                    continue;
                const double q = positions[v];
                const double dq = step_[static_cast<Eigen::Index>(i)];
                const bool atLower = q <= model_->variableLower(v) && dq < 0.0;
                const bool atUpper = q >= model_->variableUpper(v) && dq > 0.0;
                if (atLower || atUpper)
                {
                    frozen_[i] = 1;
                    groupJacobian_.col(static_cast<Eigen::Index>(i)).setZero();
                    newlyFrozen = true;
                }
            }
            if (!newlyFrozen)
                break;
        }
        for (std::size_t i = 0; i < n; ++i)
            if (frozen_[i])
                step_[static_cast<Eigen::Index>(i)] = 0.0;

        const double largest = step_.cwiseAbs().maxCoeff();
        if (largest > options_.maxJointStep)
            step_ *= options_.maxJointStep / largest;
        if (!(largest > 1e-14))
            break;  // stuck (limits or singular): more iterations will not move
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t v = static_cast<std::size_t>(variables_[i]);
            double q = positions[v] + step_[static_cast<Eigen::Index>(i)];
            if (model_->variableBounded(v))
                q = std::min(std::max(q, model_->variableLower(v)), model_->variableUpper(v));
            positions[v] = q;
        }
    }
    if (!result.success)
    {
        for (std::size_t i = 0; i < n; ++i)
            positions[variables_[i]] = best_[static_cast<Eigen::Index>(i)];
        bestResult.iterations = result.iterations;
        bestResult.success = false;
        return bestResult;
    }
    return result;
}
