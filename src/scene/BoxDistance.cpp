#include "BoxDistance.h"

#include <fcl/geometry/shape/box.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "AxisDistance.h"

namespace ompl_mgs
{
    namespace
    {
        /// A rectangle in a plane: centre, two orthonormal axes and half sides.
        struct Rectangle
        {
            Eigen::Vector2d centre;
            Eigen::Matrix2d axes;  ///< columns
            Eigen::Vector2d half;

            double distance(const Eigen::Vector2d& p) const
            {
                const Eigen::Vector2d local = axes.transpose() * (p - centre);
                return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
            }
            std::array<Eigen::Vector2d, 4> corners() const
            {
                const Eigen::Vector2d u = axes.col(0) * half.x(), v = axes.col(1) * half.y();
                return {centre + u + v, centre + u - v, centre - u + v, centre - u - v};
            }
            /// Half the rectangle's extent along unit direction n.
            double reach(const Eigen::Vector2d& n) const
            {
                return std::abs(axes.col(0).dot(n)) * half.x() + std::abs(axes.col(1).dot(n)) * half.y();
            }
        };

        /// Distance between two rectangles: 0 when no edge normal separates them (convex sets), else the
        /// nearest corner of either to the other (disjoint convex polygons are closest at a corner).
        double rectangleDistance(const Rectangle& a, const Rectangle& b)
        {
            bool separated = false;
            for (const Rectangle* r : {&a, &b})
                for (int k = 0; k < 2 && !separated; ++k)
                {
                    const Eigen::Vector2d n = r->axes.col(k);
                    separated = std::abs((b.centre - a.centre).dot(n)) > a.reach(n) + b.reach(n);
                }
            if (!separated)
                return 0.0;
            double best = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector2d& c : a.corners())
                best = std::min(best, b.distance(c));
            for (const Eigen::Vector2d& c : b.corners())
                best = std::min(best, a.distance(c));
            return best;
        }
    }  // namespace

    BoxShape boxShapeOf(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& offset)
    {
        BoxShape shape;
        shape.offset = offset;
        if (geometry.getNodeType() == fcl::GEOM_BOX)
        {
            shape.valid = true;
            shape.half = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
        }
        return shape;
    }

    std::optional<double> boxBoxDistance(const OrientedBox& a, const OrientedBox& b)
    {
        // The shared axis: a's column i within 1e-6 rad of b's column j (either sign).
        constexpr double kParallel = 1e-12;  // 1 - |cos| below this: the angle is below about 1.4e-6 rad
        int i = -1, j = -1;
        double cosine = 0.0;
        for (int p = 0; p < 3 && i < 0; ++p)
            for (int q = 0; q < 3; ++q)
            {
                const double c = a.rotation.col(p).dot(b.rotation.col(q));
                if (1.0 - std::abs(c) < kParallel)
                {
                    i = p;
                    j = q;
                    cosine = c;
                    break;
                }
            }
        if (i < 0)
            return std::nullopt;
        // b is measured as if turned onto a's axis exactly; that turn (at most about twice the angle
        // between the axes) moves none of its points farther than 2 angle |half|, taken off the result so
        // that it stays a lower bound.
        const double angle = std::sqrt(2.0 * std::max(0.0, 1.0 - std::abs(cosine)));
        const Eigen::Vector3d u = a.rotation.col(i);
        const double gapAlong = std::max(0.0, std::abs((b.centre - a.centre).dot(u)) - a.half[i] - b.half[j]);
        // Across the axis: the plane of a's two other axes, and b's two other axes projected into it.
        const int p = (i + 1) % 3, q = (i + 2) % 3;
        const Eigen::Vector3d ep = a.rotation.col(p), eq = a.rotation.col(q);
        const auto inPlane = [&](const Eigen::Vector3d& x)
        {
            return Eigen::Vector2d(x.dot(ep), x.dot(eq));
        };
        Rectangle ra{inPlane(a.centre), Eigen::Matrix2d::Identity(), Eigen::Vector2d(a.half[p], a.half[q])};
        const int s = (j + 1) % 3, t = (j + 2) % 3;
        Eigen::Vector2d bs = inPlane(b.rotation.col(s)).normalized();
        // An orthonormal pair: b's second axis is the first turned by a quarter (its sign does not matter).
        Rectangle rb{inPlane(b.centre), Eigen::Matrix2d::Identity(), Eigen::Vector2d(b.half[s], b.half[t])};
        rb.axes.col(0) = bs;
        rb.axes.col(1) = Eigen::Vector2d(-bs.y(), bs.x());
        const double across = rectangleDistance(ra, rb);
        return std::max(
            0.0, std::sqrt(gapAlong * gapAlong + across * across) - 2.0 * angle * b.half.norm() - 1e-9);
    }

    std::optional<double> boxObstacleDistance(const OrientedBox& box, const ObstacleShape& obstacle,
                                              double below)
    {
        if (obstacle.kind() != ObstacleShape::Kind::Box && obstacle.kind() != ObstacleShape::Kind::Sphere)
            return std::nullopt;
        // The bounding boxes' gap first: a lower bound, enough when it is not below what is asked.
        const Eigen::Vector3d extent = box.rotation.cwiseAbs() * box.half;
        const double gap = obstacle.boundingBoxGap(box.centre - extent, box.centre + extent);
        if (gap >= below)
            return gap;
        if (obstacle.kind() == ObstacleShape::Kind::Sphere)
            return std::max(0.0, boxPointDistance(box, obstacle.position()) - obstacle.radius() - 1e-9);
        OrientedBox other;
        obstacle.boundingBox(other.rotation, other.centre, other.half);  // a box's box is itself
        return boxBoxDistance(box, other);
    }

    double segmentBoxDistance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double radius, double below)
    {
        return convexSegmentDistance([&box](const Eigen::Vector3d& p) { return boxPointDistance(box, p); }, a,
                                     b, radius, below);
    }
}  // namespace ompl_mgs
