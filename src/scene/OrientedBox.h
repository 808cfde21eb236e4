#pragma once
// Internal to the scene module: oriented boxes and two lower bounds on distances to them, used as the last
// test before FCL for bodies that are boxes or nearly (BodyCover::hasBox).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    struct OrientedBox
    {
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< columns: the box's axes in the world
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
        Eigen::Vector3d half{Eigen::Vector3d::Zero()};
    };

    /// Distance from point p to the (solid) box; 0 inside.
    inline double boxPointDistance(const OrientedBox& box, const Eigen::Vector3d& p)
    {
        const Eigen::Vector3d local = box.rotation.transpose() * (p - box.centre);
        return (local.cwiseAbs() - box.half).cwiseMax(0.0).norm();
    }

    /// The largest gap between the boxes' projections over the 15 separating axes: when positive, a lower
    /// bound on the distance between them (projections onto a unit axis never lengthen a distance).
    inline double boxSeparation(const OrientedBox& a, const OrientedBox& b)
    {
        const Eigen::Vector3d t = b.centre - a.centre;
        double best = -std::numeric_limits<double>::infinity();
        const auto gap = [&](const Eigen::Vector3d& axis)
        {
            const double norm = axis.norm();
            if (!(norm > 1e-9))
                return;
            const Eigen::Vector3d u = axis / norm;
            const double ra = (a.rotation.transpose() * u).cwiseAbs().dot(a.half);
            const double rb = (b.rotation.transpose() * u).cwiseAbs().dot(b.half);
            best = std::max(best, std::abs(t.dot(u)) - ra - rb);
        };
        for (int i = 0; i < 3; ++i)
        {
            gap(a.rotation.col(i));
            gap(b.rotation.col(i));
        }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                gap(a.rotation.col(i).cross(b.rotation.col(j)));
        return best;
    }
}  // namespace ompl_mgs
