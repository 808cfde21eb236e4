#include "AxisDistance.h"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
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

    AxisShape enclosingCapsuleOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset)
    {
        AxisShape shape;
        shape.offset = offset;
        if (geometry.getNodeType() == fcl::GEOM_CYLINDER)
        {
            const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
            shape.valid = true;
            shape.radius = cylinder.radius;
            shape.halfLength = 0.5 * cylinder.lz;  // FCL's cylinder axis is its z axis, as its capsule's
        }
        return shape;
    }

    bool axisDistanceApplies(const ObstacleShape& o, bool point)
    {
        // A mesh is its triangles: the distance to them is not convex along a segment.
        return point || o.kind() != ObstacleShape::Kind::Mesh;
    }

    double segmentObstacleDistance(const ObstacleShape& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double radius, double below)
    {
        return convexSegmentDistance([&o](const Eigen::Vector3d& p) { return o.distance(p); }, a, b, radius,
                                     below);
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
