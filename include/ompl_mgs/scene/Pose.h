#pragma once
// A rigid pose as MoveIt writes it (geometry_msgs/Pose): a position and a unit quaternion.

#include <Eigen/Geometry>

namespace ompl_mgs
{
    struct Pose
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /// Always unit length once read from a file (the readers normalise and reject zero quaternions).
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};

        Eigen::Isometry3d toIsometry() const
        {
            Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
            transform.linear() = orientation.toRotationMatrix();
            transform.translation() = position;
            return transform;
        }

        /// Exact comparison (used to check that writing and reading a file gives back the same data).
        bool operator==(const Pose& other) const
        {
            return position == other.position && orientation.coeffs() == other.orientation.coeffs();
        }
        bool operator!=(const Pose& other) const { return !(*this == other); }
    };
}  // namespace ompl_mgs
