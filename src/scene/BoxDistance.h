#pragma once
// Internal to the scene module: exact distances of a robot's box-shaped bodies, so that a certified motion's
// last resort near contact (RobotValidityChecker::exactWorldClearance, exactSelfDistance) needs no GJK for
// a mobile base's chassis against boxes, or for an arm's capsules against the chassis. Each result is a
// lower bound within 1e-9 m of the true distance (0 when the shapes touch or overlap).

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/scene/ObstacleShape.h>

#include <Eigen/Geometry>
#include <limits>
#include <optional>

#include "OrientedBox.h"

namespace ompl_mgs
{
    /// A box body of the robot: its half sides at offset in its link's frame.
    struct BoxShape
    {
        bool valid{false};  ///< false: not a box
        Eigen::Vector3d half{Eigen::Vector3d::Zero()};
        Eigen::Isometry3d offset{Eigen::Isometry3d::Identity()};

        /// The box placed by its link's pose.
        OrientedBox placed(const Eigen::Isometry3d& pose) const
        {
            const Eigen::Isometry3d p = pose * offset;
            return {p.linear(), p.translation(), half};
        }
    };

    /// geometry (at offset in its link's frame) as a BoxShape; valid only for FCL boxes.
    BoxShape boxShapeOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset);

    /// The distance between two boxes that share an axis direction (an edge of one parallel to an edge of
    /// the other within 1e-6 rad: a planar base's chassis and upright obstacles), in closed form: along the
    /// shared axis the gap of two intervals, across it the distance of two rectangles; the Euclidean sum of
    /// both (the boxes' difference is a prism). No value when no axis is shared.
    std::optional<double> boxBoxDistance(const OrientedBox& a, const OrientedBox& b);

    /// The distance of a box to a box or sphere obstacle in closed form: a lower bound, exact up to 1e-9 m
    /// when below `below` (at or above it, the bounding boxes' gap may be all that is measured); none for
    /// other obstacles or when the boxes share no axis direction (FCL then).
    std::optional<double> boxObstacleDistance(const OrientedBox& box, const ObstacleShape& obstacle,
                                              double below);

    /// The distance from the segment [a, b] grown by radius (a capsule, or a sphere when a == b) to the box:
    /// within 1e-9 m when below `below`, else some lower bound of at least `below`.
    double segmentBoxDistance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double radius, double below = std::numeric_limits<double>::infinity());
}  // namespace ompl_mgs
