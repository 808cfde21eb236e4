#include "AxisDistance.h"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    AxisShape axisShapeOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset)
    {
        AxisShape shape;
        shape.offset = offset;
        if (geometry.getNodeType() == fcl::GEOM_SPHERE)
        {
            shape.valid = true;
            shape.radius = static_cast<const fcl::Sphered&>(geometry).radius;
        }
        else if (geometry.getNodeType() == fcl::GEOM_CAPSULE)
        {
            const auto& capsule = static_cast<const fcl::Capsuled&>(geometry);
            shape.valid = true;
            shape.radius = capsule.radius;
            shape.halfLength = 0.5 * capsule.lz;
        }
        return shape;
    }

    bool axisDistanceApplies(const ObstacleShape& o, bool point)
    {
        // A mesh is its triangles: the distance to them is not convex along a segment.
        return point || o.kind() != ObstacleShape::Kind::Mesh;
    }

    double segmentObstacleDistance(const ObstacleShape& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double radius)
    {
        const Eigen::Vector3d d = b - a;
        const double length = d.norm();
        if (length <= 1e-12)
            return o.distance(a) - radius - length;
        // f(s) = distance(a + s d) is convex and length-Lipschitz on [0, 1]: golden-section search keeps a
        // minimiser in [lo, hi]; every value there is at least the best seen less length * (hi - lo).
        constexpr double kInverseGolden = 0.6180339887498949;
        constexpr double kSlack = 1e-9;  // metres the bound may stay below the distance
        double lo = 0.0, hi = 1.0;
        double x1 = hi - kInverseGolden * (hi - lo), x2 = lo + kInverseGolden * (hi - lo);
        double f1 = o.distance(a + x1 * d), f2 = o.distance(a + x2 * d);
        double best = std::min({o.distance(a), o.distance(b), f1, f2});
        while (length * (hi - lo) > kSlack)
        {
            if (f1 <= f2)
            {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - kInverseGolden * (hi - lo);
                f1 = o.distance(a + x1 * d);
                best = std::min(best, f1);
            }
            else
            {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + kInverseGolden * (hi - lo);
                f2 = o.distance(a + x2 * d);
                best = std::min(best, f2);
            }
        }
        // Rounding in the comparisons above can only err by about 1e-16 m per step; kSlack covers it.
        return best - length * (hi - lo) - kSlack - radius;
    }

    namespace
    {
        double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& d)
        {
            const double dd = d.squaredNorm();
            const double s = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
            return (a + s * d - p).norm();
        }
    }  // namespace

    double segmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                  const Eigen::Vector3d& b0, const Eigen::Vector3d& b1)
    {
        // The distance |A(s) - B(t)| is convex on [0, 1]^2: its minimum is on the boundary (an end against
        // the other segment) or at the lines' closest points when both lie inside. Each candidate is
        // computed in a form that cannot overstate it by more than rounding (no near-parallel solve).
        const Eigen::Vector3d d1 = a1 - a0, d2 = b1 - b0;
        double best = std::min({pointSegmentDistance(a0, b0, d2), pointSegmentDistance(a1, b0, d2),
                                pointSegmentDistance(b0, a0, d1), pointSegmentDistance(b1, a0, d1)});
        const Eigen::Vector3d n = d1.cross(d2);
        const double nn = n.squaredNorm();
        // Lines within 1e-10 rad of parallel: along their overlap the distance varies by less than 1e-10 m
        // per metre, so the ends hold the minimum.
        if (nn > 1e-20 * d1.squaredNorm() * d2.squaredNorm())
        {
            const Eigen::Vector3d r = b0 - a0;
            const double s = r.cross(d2).dot(n) / nn, t = r.cross(d1).dot(n) / nn;
            if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)
                best = std::min(best, std::abs(r.dot(n)) / std::sqrt(nn));
        }
        return best;
    }
}  // namespace ompl_mgs
