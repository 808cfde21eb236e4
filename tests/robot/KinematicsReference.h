#pragma once
// Reference kinematics of the robot tests, written independently of RobotModel: DH transforms (Franka's
// Craig table, UR's standard one), URDF origins and random positions within a model's limits.

#include <ompl_mgs/robot/RobotModel.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace ompl_mgs_test
{
    /// Craig's (modified) DH transform: Rx(alpha) Tx(a) Rz(theta) Tz(d).
    inline Eigen::Isometry3d craig(double a, double alpha, double d, double theta)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
        t.translate(Eigen::Vector3d(a, 0, 0));
        t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
        t.translate(Eigen::Vector3d(0, 0, d));
        return t;
    }

    /// Flange pose from Franka's published DH table (q: the seven arm joints).
    inline Eigen::Isometry3d pandaFlangeDh(const double* q)
    {
        const double a[8] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
        const double d[8] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
        const double alpha[8] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2, 0};
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        for (int i = 0; i < 8; ++i)
            t = t * craig(a[i], alpha[i], d[i], i < 7 ? q[i] : 0.0);
        return t;
    }

    /// Standard DH transform: Rz(theta) Tz(d) Tx(a) Rx(alpha).
    inline Eigen::Isometry3d standardDh(double a, double alpha, double d, double theta)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
        t.translate(Eigen::Vector3d(0, 0, d));
        t.translate(Eigen::Vector3d(a, 0, 0));
        t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
        return t;
    }

    /// A UR10e's tool0 in its DH base frame, from UR's published standard DH parameters (q: six joints).
    inline Eigen::Isometry3d ur10eToolDh(const double* q)
    {
        const double d[6] = {0.1807, 0, 0, 0.17415, 0.11985, 0.11655};
        const double a[6] = {0, -0.6127, -0.57155, 0, 0, 0};
        const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        for (int i = 0; i < 6; ++i)
            t = t * standardDh(a[i], alpha[i], d[i], q[i]);
        return t;
    }

    /// A URDF <origin xyz rpy>: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
    inline Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy)
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = xyz;
        t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        return t;
    }

    /// Uniform positions within the limits ([-1, 1] where a limit is infinite).
    inline std::vector<double> randomPositions(const ompl_mgs::RobotModel& model, std::mt19937_64& rng)
    {
        std::vector<double> q(model.variableCount());
        for (std::size_t i = 0; i < q.size(); ++i)
        {
            double lo = model.variableLower(i), hi = model.variableUpper(i);
            if (!std::isfinite(lo) || !std::isfinite(hi))
                lo = -1, hi = 1;
            q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        return q;
    }
}  // namespace ompl_mgs_test
