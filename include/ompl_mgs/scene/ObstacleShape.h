#pragma once
// One obstacle of a collision world, ready for exact point queries: the signed distance of a point to a
// box, sphere, cylinder or cone (FCL's solids), the distance to a mesh's triangles (FCL's meshes are
// surfaces), and what contact proofs need (a point deep inside near a ball, the farthest deep point).
// Immutable; queries are const and allocate nothing.

#include <fcl/narrowphase/collision_object.h>
#include <ompl_mgs/robot/TriangleBvh.h>

#include <Eigen/Geometry>
#include <limits>
#include <memory>

namespace ompl_mgs
{
    class ObstacleShape
    {
      public:
        enum class Kind
        {
            Box,
            Sphere,
            Cylinder,
            Cone,
            Mesh,
            Other  ///< any other FCL geometry: only its bounding box is used (a lower bound)
        };

        /// The obstacle of a placed FCL object (its AABB computed).
        explicit ObstacleShape(const fcl::CollisionObjectd& object);

        /// Solids: signed distance (negative inside); meshes: distance to the nearest triangle (searched no
        /// farther than upperBound, which is returned when nothing is nearer); Other: the distance to its
        /// bounding box, a lower bound.
        double distance(const Eigen::Vector3d& p,
                        double upperBound = std::numeric_limits<double>::infinity()) const;

        /// A point at depth at least margin inside the solid lies within distance reach - margin of c: the
        /// ball of radius reach about c overlaps the solid by margin. Box, sphere and cylinder only (false
        /// for the others); a witness point is searched and its depth verified, so true is a proof.
        bool overlapsBall(const Eigen::Vector3d& c, double reach, double margin) const;
        /// The largest distance from q of a point at depth at least margin inside the solid (box, sphere,
        /// cylinder), -infinity for the other kinds or when the solid is thinner than 2 margin.
        double farthestDeepPoint(const Eigen::Vector3d& q, double margin) const;

        /// A box holding the obstacle, in the planning frame: the box itself, a cylinder's or cone's
        /// bounding box, a mesh's box in its own frame, or (Other, spheres) the world bounding box.
        void boundingBox(Eigen::Matrix3d& rotation, Eigen::Vector3d& centre, Eigen::Vector3d& half) const;

        Kind kind() const { return kind_; }
        /// The obstacle's origin in the planning frame (a sphere's centre) and a sphere's, cylinder's or
        /// cone's radius.
        const Eigen::Vector3d& position() const { return translation_; }
        double radius() const { return radius_; }
        /// Box, sphere, cylinder or cone: FCL collides the solid.
        bool solid() const { return kind_ != Kind::Mesh && kind_ != Kind::Other; }
        const Eigen::Vector3d& lower() const { return lower_; }  ///< world bounding box
        const Eigen::Vector3d& upper() const { return upper_; }
        /// The gap between the world bounding box and the box [lower, upper]: a lower bound on the distance
        /// from anything inside that box.
        double boundingBoxGap(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) const
        {
            return (lower_ - upper).cwiseMax(lower - upper_).cwiseMax(0.0).norm();
        }

      private:
        /// Signed distance and the nearest boundary direction, in the obstacle's frame (solids).
        double localDistance(const Eigen::Vector3d& local) const;
        Eigen::Vector3d toLocal(const Eigen::Vector3d& p) const { return rotationT_ * (p - translation_); }

        Kind kind_{Kind::Other};
        Eigen::Matrix3d rotationT_{Eigen::Matrix3d::Identity()};  ///< local = rotationT_ (p - translation_)
        Eigen::Vector3d translation_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d half_{Eigen::Vector3d::Zero()};  ///< box half sides; cylinder and cone: (r, r, h/2)
        double radius_{0.0};
        std::shared_ptr<const TriangleBvh> mesh_;  ///< in the obstacle's frame
        Eigen::Vector3d lower_{Eigen::Vector3d::Zero()}, upper_{Eigen::Vector3d::Zero()};
    };
}  // namespace ompl_mgs
