#pragma once
// Internal to the scene module: exact distances of spheres and capsules (a segment swept by a ball), the
// robot shapes whose distance to an obstacle or to each other needs no GJK. The motion validator's last
// resort near contact (RobotValidityChecker::exactWorldClearance, exactSelfDistance) uses them instead of
// FCL's distance where both shapes allow it: the same number (FCL's GJK can only overstate it, by its
// tolerance) at a fraction of the cost.

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/scene/ObstacleShape.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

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

    /// The capsule that holds a cylinder (the same axis and radius; at offset in its link's frame): its
    /// distances are lower bounds on the cylinder's, which is its caps' height shorter at most. Valid only
    /// for cylinders.
    AxisShape enclosingCapsuleOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset);

    /// Whether segmentObstacleDistance is exact (up to 1e-9 m) for o: a convex distance function (solids,
    /// and Other's bounding box, a lower bound) or a point (a == b) against any obstacle.
    bool axisDistanceApplies(const ObstacleShape& o, bool point);

    /// A lower bound, within 1e-9 m of the truth when that is below `below`, on the signed distance from the
    /// segment [a, b] grown by radius to obstacle o (axisDistanceApplies must hold): convexSegmentDistance
    /// (the distance to a convex obstacle is convex along the segment).
    double segmentObstacleDistance(const ObstacleShape& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double radius, double below = std::numeric_limits<double>::infinity());

    /// A lower bound on min over the segment [a, b] of distance(p) - radius, for a convex, 1-Lipschitz
    /// distance function (a convex solid's signed distance), within 1e-9 m of the truth when that is below
    /// `below` (else it may stop at any bound of at least `below`): golden-section search along the
    /// segment, less the Lipschitz slack of the last bracket.
    template <class Distance>
    double convexSegmentDistance(const Distance& distance, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double radius, double below = std::numeric_limits<double>::infinity())
    {
        const Eigen::Vector3d d = b - a;
        const double length = d.norm();
        if (length <= 1e-12)
            return distance(a) - radius - length;
        // f(s) = distance(a + s d) is convex and length-Lipschitz on [0, 1]: golden-section search keeps a
        // minimiser in [lo, hi]; every value there is at least the best seen less length * (hi - lo).
        constexpr double kInverseGolden = 0.6180339887498949;
        constexpr double kSlack = 1e-9;  // metres the bound may stay below the distance
        double lo = 0.0, hi = 1.0;
        double x1 = hi - kInverseGolden * (hi - lo), x2 = lo + kInverseGolden * (hi - lo);
        double f1 = distance(a + x1 * d), f2 = distance(a + x2 * d);
        double best = std::min({distance(a), distance(b), f1, f2});
        while (length * (hi - lo) > kSlack)
        {
            // Far enough: a certificate asking for `below` needs no more digits.
            if (best - length * (hi - lo) - kSlack - radius >= below)
                break;
            if (f1 <= f2)
            {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - kInverseGolden * (hi - lo);
                f1 = distance(a + x1 * d);
                best = std::min(best, f1);
            }
            else
            {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + kInverseGolden * (hi - lo);
                f2 = distance(a + x2 * d);
                best = std::min(best, f2);
            }
        }
        // Rounding in the comparisons above can only err by about 1e-16 m per step; kSlack covers it.
        return best - length * (hi - lo) - kSlack - radius;
    }

    /// Distance between segments [a0, a1] and [b0, b1] (closed form).
    double segmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                  const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);
}  // namespace ompl_mgs
