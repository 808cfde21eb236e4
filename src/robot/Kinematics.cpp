// Forward kinematics and geometric Jacobians. Joints are stored parents first, so one pass over them gives
// every link pose; nothing here allocates.

#include <ompl_mgs/robot/RobotModel.h>

#include <cmath>

#include "JointFrames.h"
#include "RobotModelData.h"

namespace ompl_mgs
{
    namespace
    {
        /// Two unit vectors spanning the plane of a planar joint (normal n), with u x v = n.
        /// Value of a one-variable joint, following mimic joints to their source variable.
        double jointValue(const RobotModel::Data& d, std::size_t j, const double* q)
        {
            const Joint& joint = d.joints[j];
            if (joint.mimicJoint >= 0)
                return d.mimicMultiplier[j] * q[d.mimicSource[j]] + d.mimicOffset[j];
            return q[joint.firstVariable];
        }

        /// frame * motion of joint j at positions q, written into out (out may not alias frame).
        void applyMotion(const RobotModel::Data& d, std::size_t j, const double* q,
                         const Eigen::Isometry3d& frame, Eigen::Isometry3d& out)
        {
            const Joint& joint = d.joints[j];
            switch (joint.type)
            {
                case JointType::Fixed:
                    out = frame;
                    return;
                case JointType::Revolute:
                case JointType::Continuous:
                {
                    const double angle = jointValue(d, j, q);
                    out.translation() = frame.translation();
                    if (d.axisIsZ[j])
                    {
                        // Most URDF joints turn about z: R * Rz(angle) only mixes R's first two columns.
                        const double c = std::cos(angle), s = std::sin(angle);
                        const auto& r = frame.linear();
                        out.linear().col(0) = c * r.col(0) + s * r.col(1);
                        out.linear().col(1) = c * r.col(1) - s * r.col(0);
                        out.linear().col(2) = r.col(2);
                    }
                    else
                        out.linear() =
                            frame.linear() * Eigen::AngleAxisd(angle, joint.axis).toRotationMatrix();
                    return;
                }
                case JointType::Prismatic:
                    out.linear() = frame.linear();
                    out.translation() =
                        frame.translation() + frame.linear() * (joint.axis * jointValue(d, j, q));
                    return;
                case JointType::Planar:
                {
                    Eigen::Vector3d u, v;
                    detail::planeBasis(joint.axis, u, v);
                    const double* p = q + joint.firstVariable;
                    out.translation() = frame.translation() + frame.linear() * (p[0] * u + p[1] * v);
                    out.linear() = frame.linear() * Eigen::AngleAxisd(p[2], joint.axis).toRotationMatrix();
                    return;
                }
                case JointType::Floating:
                {
                    const double* p = q + joint.firstVariable;
                    out.translation() =
                        frame.translation() + frame.linear() * Eigen::Vector3d(p[0], p[1], p[2]);
                    out.linear() = frame.linear() * detail::floatingRotation(p);
                    return;
                }
            }
        }
    }  // namespace

    void RobotModel::forwardKinematics(const double* positions, Eigen::Isometry3d* out) const
    {
        const Data& d = *d_;
        out[0].setIdentity();
        Eigen::Isometry3d frame;
        for (std::size_t j = 0; j < d.joints.size(); ++j)
        {
            const Joint& joint = d.joints[j];
            frame = out[joint.parentLink] * joint.origin;
            applyMotion(d, j, positions, frame, out[joint.childLink]);
        }
    }

    void RobotModel::jacobian(const double* positions, std::size_t link, const Eigen::Vector3d& pointInLink,
                              Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const
    {
        const Data& d = *d_;
        J.setZero();
        const std::vector<int>& path = d.pathJoints.at(link);

        // First pass: the world position of the point.
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(), frame, next;
        for (int j : path)
        {
            frame = pose * d.joints[j].origin;
            applyMotion(d, j, positions, frame, pose);
        }
        const Eigen::Vector3d point = pose * pointInLink;

        // Second pass: each joint's contribution, from its frame before its own motion.
        pose.setIdentity();
        for (int j : path)
        {
            const Joint& joint = d.joints[j];
            frame = pose * joint.origin;
            const Eigen::Matrix3d& R = frame.linear();
            const Eigen::Vector3d& o = frame.translation();
            switch (joint.type)
            {
                case JointType::Fixed:
                    break;
                case JointType::Revolute:
                case JointType::Continuous:
                {
                    const int column = joint.mimicJoint >= 0 ? d.mimicSource[j] : joint.firstVariable;
                    const double scale = joint.mimicJoint >= 0 ? d.mimicMultiplier[j] : 1.0;
                    const Eigen::Vector3d axis = R * joint.axis;
                    J.block<3, 1>(0, column) += scale * axis.cross(point - o);
                    J.block<3, 1>(3, column) += scale * axis;
                    break;
                }
                case JointType::Prismatic:
                {
                    const int column = joint.mimicJoint >= 0 ? d.mimicSource[j] : joint.firstVariable;
                    const double scale = joint.mimicJoint >= 0 ? d.mimicMultiplier[j] : 1.0;
                    J.block<3, 1>(0, column) += scale * (R * joint.axis);
                    break;
                }
                case JointType::Planar:
                {
                    Eigen::Vector3d u, v;
                    detail::planeBasis(joint.axis, u, v);
                    const int c = joint.firstVariable;
                    const double* p = positions + c;
                    const Eigen::Vector3d axis = R * joint.axis;
                    const Eigen::Vector3d center = o + R * (p[0] * u + p[1] * v);
                    J.block<3, 1>(0, c) += R * u;
                    J.block<3, 1>(0, c + 1) += R * v;
                    J.block<3, 1>(0, c + 2) += axis.cross(point - center);
                    J.block<3, 1>(3, c + 2) += axis;
                    break;
                }
                case JointType::Floating:
                {
                    const int c = joint.firstVariable;
                    const double* p = positions + c;
                    for (int k = 0; k < 3; ++k)
                        J.block<3, 1>(0, c + k) += R.col(k);
                    Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
                    const double norm = q.norm();
                    if (norm > 0)
                    {
                        q.coeffs() /= norm;
                        const Eigen::Vector3d center = o + R * Eigen::Vector3d(p[0], p[1], p[2]);
                        // d(q/|q|)/dq_i gives angular velocity 2 vec(e_i * conj(q)) / |q| in the joint frame.
                        for (int k = 0; k < 4; ++k)
                        {
                            Eigen::Quaterniond e(0, 0, 0, 0);
                            e.coeffs()[k] = 1.0;  // coeffs order x y z w = variable order
                            const Eigen::Vector3d omega = R * ((e * q.conjugate()).vec() * (2.0 / norm));
                            J.block<3, 1>(0, c + 3 + k) += omega.cross(point - center);
                            J.block<3, 1>(3, c + 3 + k) += omega;
                        }
                    }
                    break;
                }
            }
            applyMotion(d, j, positions, frame, next);
            pose = next;
        }
    }
}  // namespace ompl_mgs
