#pragma once
// Pieces of a joint's motion that the model's kinematics (Kinematics.cpp) and the cover checker's fast
// kinematics (FastKinematics.cpp) must compute identically: the two disagreeing would make the cover checker
// and FCL see different poses.

#include <Eigen/Geometry>
#include <cmath>

namespace ompl_mgs::detail
{
    /// The in-plane axes (u, v) of a planar joint with normal n. A z normal keeps the plane's own x and y, so
    /// that x/y mean what they say.
    inline void planeBasis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v)
    {
        if (std::abs(n.z() - 1.0) < 1e-12)
            u = Eigen::Vector3d::UnitX();
        else
            u = n.unitOrthogonal();
        v = n.cross(u);
    }

    /// The rotation of a floating joint's variables p (x, y, z, qx, qy, qz, qw), normalised; identity for a
    /// zero quaternion.
    inline Eigen::Matrix3d floatingRotation(const double* p)
    {
        Eigen::Quaterniond rotation(p[6], p[3], p[4], p[5]);
        const double norm = rotation.norm();
        if (norm > 0)
            rotation.coeffs() /= norm;
        else
            rotation.setIdentity();
        return rotation.toRotationMatrix();
    }
}  // namespace ompl_mgs::detail
