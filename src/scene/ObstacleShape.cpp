#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/scene/ObstacleShape.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mgs
{
    namespace
    {
        /// Signed distance from offsets q (q_i > 0: outside along axis i) of a box-like region.
        template <int N>
        double fromOffsets(const Eigen::Matrix<double, N, 1>& q)
        {
            return q.maxCoeff() > 0.0 ? q.cwiseMax(0.0).norm() : q.maxCoeff();
        }
    }  // namespace

    ObstacleShape::ObstacleShape(const fcl::CollisionObjectd& object)
    {
        const fcl::CollisionGeometryd& geometry = *object.collisionGeometry();
        const fcl::Transform3d& pose = object.getTransform();
        rotationT_ = pose.linear().transpose();
        translation_ = pose.translation();
        lower_ = object.getAABB().min_;
        upper_ = object.getAABB().max_;
        switch (geometry.getNodeType())
        {
            case fcl::GEOM_BOX:
                kind_ = Kind::Box;
                half_ = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
                return;
            case fcl::GEOM_SPHERE:
                kind_ = Kind::Sphere;
                radius_ = static_cast<const fcl::Sphered&>(geometry).radius;
                return;
            case fcl::GEOM_CYLINDER:
            {
                const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
                kind_ = Kind::Cylinder;
                radius_ = cylinder.radius;
                half_ = Eigen::Vector3d(cylinder.radius, cylinder.radius, 0.5 * cylinder.lz);
                return;
            }
            case fcl::GEOM_CONE:
            {
                const auto& cone = static_cast<const fcl::Coned&>(geometry);
                kind_ = Kind::Cone;
                radius_ = cone.radius;
                half_ = Eigen::Vector3d(cone.radius, cone.radius, 0.5 * cone.lz);
                return;
            }
            default:
                break;
        }
        if (const auto* model = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(&geometry))
        {
            std::vector<Eigen::Vector3d> vertices(model->vertices, model->vertices + model->num_vertices);
            std::vector<TriangleBvh::Triangle> triangles;
            triangles.reserve(static_cast<std::size_t>(model->num_tris));
            for (int t = 0; t < model->num_tris; ++t)
                triangles.push_back({static_cast<int>(model->tri_indices[t][0]),
                                     static_cast<int>(model->tri_indices[t][1]),
                                     static_cast<int>(model->tri_indices[t][2])});
            if (!triangles.empty())
            {
                kind_ = Kind::Mesh;
                mesh_ = std::make_shared<const TriangleBvh>(std::move(vertices), std::move(triangles));
                return;
            }
        }
        kind_ = Kind::Other;
    }

    double ObstacleShape::localDistance(const Eigen::Vector3d& local) const
    {
        switch (kind_)
        {
            case Kind::Box:
                return fromOffsets<3>(local.cwiseAbs() - half_);
            case Kind::Sphere:
                return local.norm() - radius_;
            case Kind::Cylinder:
                return fromOffsets<2>(
                    Eigen::Vector2d(local.head<2>().norm() - radius_, std::abs(local.z()) - half_.z()));
            case Kind::Cone:
            {
                // In the (radius, height) half-plane the cone is the triangle (0, -h/2), (r, -h/2), (0, h/2).
                const double h = 2.0 * half_.z();
                const Eigen::Vector3d q(local.head<2>().norm(), local.z(), 0.0);
                const bool inside = q.y() >= -half_.z() && q.x() <= radius_ * (half_.z() - q.y()) / h;
                if (!inside)
                    return (closestPointOnTriangle(q, Eigen::Vector3d(0, -half_.z(), 0),
                                                   Eigen::Vector3d(radius_, -half_.z(), 0),
                                                   Eigen::Vector3d(0, half_.z(), 0)) -
                            q)
                        .norm();
                const double slant = std::sqrt(h * h + radius_ * radius_);
                return -std::min(q.y() + half_.z(),
                                 -((q.x() - radius_) * h + (q.y() + half_.z()) * radius_) / slant);
            }
            default:
                return 0.0;
        }
    }

    double ObstacleShape::distance(const Eigen::Vector3d& p, double upperBound) const
    {
        switch (kind_)
        {
            case Kind::Mesh:
                return mesh_->distance(toLocal(p), upperBound);
            case Kind::Other:
                return (lower_ - p).cwiseMax(p - upper_).cwiseMax(0.0).norm();
            default:
                return localDistance(toLocal(p));
        }
    }

    bool ObstacleShape::overlapsBall(const Eigen::Vector3d& c, double reach, double margin) const
    {
        if (kind_ != Kind::Box && kind_ != Kind::Sphere && kind_ != Kind::Cylinder)
            return false;
        const Eigen::Vector3d local = toLocal(c);
        const double d = localDistance(local);
        if (d <= -margin)
            return reach > margin;  // the centre itself is deep inside
        if (d >= reach - 2.0 * margin)
            return false;
        // A witness: step from c past the nearest boundary point by 2 margin, then check its depth.
        Eigen::Vector3d witness = local;
        if (d > 0.0)
        {
            Eigen::Vector3d nearest = local;
            if (kind_ == Kind::Box)
                nearest = local.cwiseMax(-half_).cwiseMin(half_);
            else if (kind_ == Kind::Sphere)
                nearest = local * (radius_ / local.norm());
            else
            {
                const double rho = local.head<2>().norm();
                if (rho > radius_)
                    nearest.head<2>() *= radius_ / rho;
                nearest.z() = std::clamp(local.z(), -half_.z(), half_.z());
            }
            const Eigen::Vector3d toward = nearest - local;
            witness = local + toward * ((d + 2.0 * margin) / toward.norm());
        }
        else
        {
            // Shallow inside: 2 margin further from the nearest face.
            if (kind_ == Kind::Box)
            {
                int axis = 0;
                (local.cwiseAbs() - half_).maxCoeff(&axis);
                witness[axis] -= std::copysign(2.0 * margin, local[axis]);
            }
            else if (kind_ == Kind::Sphere)
                witness = local * std::max(0.0, 1.0 - 2.0 * margin / std::max(local.norm(), 1e-300));
            else
            {
                const double rho = local.head<2>().norm();
                if (radius_ - rho < half_.z() - std::abs(local.z()) && rho > 0.0)
                    witness.head<2>() *= std::max(0.0, 1.0 - 2.0 * margin / rho);
                else
                    witness.z() -= std::copysign(2.0 * margin, local.z());
            }
        }
        return (witness - local).norm() <= reach - margin && localDistance(witness) <= -margin;
    }

    void ObstacleShape::boundingBox(Eigen::Matrix3d& rotation, Eigen::Vector3d& centre,
                                    Eigen::Vector3d& half) const
    {
        switch (kind_)
        {
            case Kind::Box:
            case Kind::Cylinder:
            case Kind::Cone:
                rotation = rotationT_.transpose();
                centre = translation_;
                half = half_;
                return;
            case Kind::Mesh:
                rotation = rotationT_.transpose();
                centre = translation_ + rotation * (0.5 * (mesh_->lower() + mesh_->upper()));
                half = 0.5 * (mesh_->upper() - mesh_->lower());
                return;
            default:
                rotation.setIdentity();
                centre = 0.5 * (lower_ + upper_);
                half = 0.5 * (upper_ - lower_);
                return;
        }
    }

    double ObstacleShape::farthestDeepPoint(const Eigen::Vector3d& q, double margin) const
    {
        const Eigen::Vector3d local = toLocal(q);
        switch (kind_)
        {
            case Kind::Box:
            {
                const Eigen::Vector3d shrunk = half_ - Eigen::Vector3d::Constant(margin);
                if (shrunk.minCoeff() <= 0.0)
                    break;
                return (local.cwiseAbs() + shrunk).norm();
            }
            case Kind::Sphere:
                if (radius_ <= margin)
                    break;
                return local.norm() + radius_ - margin;
            case Kind::Cylinder:
                if (radius_ <= margin || half_.z() <= margin)
                    break;
                return std::hypot(local.head<2>().norm() + radius_ - margin,
                                  std::abs(local.z()) + half_.z() - margin);
            default:
                break;
        }
        return -std::numeric_limits<double>::infinity();
    }
}  // namespace ompl_mgs
