#pragma once
// A static bounding-box tree over a triangle mesh: exact point-to-surface distances and, for closed meshes,
// inside tests. Built once; every query is const, so any number of threads may share one tree.
// Used for the sphere covers of meshed links (SphereCover.h) and for distances to meshed obstacles.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace ompl_mgs
{
    /// The point of triangle (a, b, c) closest to p (exact up to rounding; degenerate triangles included).
    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c);

    class TriangleBvh
    {
      public:
        using Triangle = std::array<int, 3>;

        /// @throws std::invalid_argument when a triangle refers to a vertex that does not exist
        TriangleBvh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles);

        /// Distance from p to the nearest triangle; the search gives up on anything farther than
        /// upperBound and then returns upperBound.
        double distance(const Eigen::Vector3d& p,
                        double upperBound = std::numeric_limits<double>::infinity()) const;

        /// Every edge is shared by exactly two triangles that run through it in opposite directions
        /// (vertices at the same position count as one), so the mesh bounds a volume.
        bool closed() const { return closed_; }
        /// Whether p is inside the volume of a closed mesh: a ray from p crosses the surface an odd number
        /// of times. Rays that graze an edge or vertex are replaced by other directions; false when every
        /// direction grazes, and always false for meshes that are not closed (so "inside" is never
        /// claimed wrongly).
        bool inside(const Eigen::Vector3d& p) const;
        /// Whether the (non-collapsed) triangles form one piece, connected through shared edges.
        bool connected() const { return connected_; }
        /// Volume enclosed by a closed mesh (0 when not closed).
        double volume() const { return volume_; }
        double area() const { return area_; }

        const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
        const std::vector<Triangle>& triangles() const { return triangles_; }
        const Eigen::Vector3d& lower() const { return lower_; }
        const Eigen::Vector3d& upper() const { return upper_; }

      private:
        struct Node
        {
            Eigen::Vector3d lower{Eigen::Vector3d::Zero()}, upper{Eigen::Vector3d::Zero()};
            std::int32_t first{0};  ///< leaf: first index into order_; inner: left child (right = first + 1)
            std::int32_t count{0};  ///< triangles of a leaf, 0 for an inner node
        };
        void build(int index, int first, int count, const std::vector<Eigen::Vector3d>& centroids);
        /// Crossings of the ray p + t d (t > 0) with the surface; -1 when the ray grazes an edge or vertex.
        int crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const;

        std::vector<Eigen::Vector3d> vertices_;
        std::vector<Triangle> triangles_;
        std::vector<std::int32_t> order_;  ///< triangle indices, grouped by leaf
        std::vector<Node> nodes_;          ///< nodes_[0] is the root
        Eigen::Vector3d lower_{Eigen::Vector3d::Zero()}, upper_{Eigen::Vector3d::Zero()};
        bool closed_{false};
        bool connected_{false};
        double volume_{0.0};
        double area_{0.0};
    };
}  // namespace ompl_mgs
