#pragma once
// Internal to the scene module: exact distances of spheres and capsules (a segment swept by a ball), the
// robot shapes whose distance to an obstacle or to each other needs no GJK. The motion validator's last
// resort near contact (RobotValidityChecker::exactWorldClearance, exactSelfDistance) uses them instead of
// FCL's distance where both shapes allow it: the same number (FCL's GJK can only overstate it, by its
// tolerance) at a fraction of the cost.

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/scene/ObstacleShape.h>

#include <Eigen/Geometry>

namespace ompl_mgs
{
    /// A sphere (halfLength 0) or a capsule: the points within radius of the segment from offset * (0, 0,
    /// -halfLength) to offset * (0, 0, halfLength) (FCL's capsule axis is its z axis).
    struct AxisShape
    {
        bool valid{false};  ///< false: another shape (FCL measures it)
        double radius{0.0};
        double halfLength{0.0};
        Eigen::Isometry3d offset{Eigen::Isometry3d::Identity()};

        /// The segment's ends placed by pose.
        void ends(const Eigen::Isometry3d& pose, Eigen::Vector3d& a, Eigen::Vector3d& b) const
        {
            const Eigen::Isometry3d placed = pose * offset;
            const Eigen::Vector3d axis = placed.linear().col(2) * halfLength;
            a = placed.translation() - axis;
            b = placed.translation() + axis;
        }
    };

    /// geometry (at offset in its link's frame) as an AxisShape; valid only for spheres and capsules.
    AxisShape axisShapeOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset);

    /// Whether segmentObstacleDistance is exact (up to 1e-9 m) for o: a convex distance function (solids,
    /// and Other's bounding box, a lower bound) or a point (a == b) against any obstacle.
    bool axisDistanceApplies(const ObstacleShape& o, bool point);

    /// A lower bound, within 1e-9 m of the truth, on the signed distance from the segment [a, b] grown by
    /// radius to obstacle o (axisDistanceApplies must hold): golden-section search of the distance along
    /// the segment (convex for a convex obstacle), less the Lipschitz slack of the last bracket.
    double segmentObstacleDistance(const ObstacleShape& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double radius);

    /// Distance between segments [a0, a1] and [b0, b1] (closed form).
    double segmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                  const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);
}  // namespace ompl_mgs
