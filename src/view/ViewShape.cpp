#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <ompl_mgs/view/ViewShape.h>

namespace ompl_mgs
{
    namespace
    {
        template <typename BV>
        bool fromBvh(const fcl::CollisionGeometryd& geometry, ViewShape& shape)
        {
            const auto* model = dynamic_cast<const fcl::BVHModel<BV>*>(&geometry);
            if (model == nullptr || model->vertices == nullptr)
                return false;
            shape.kind = "mesh";
            for (int i = 0; i < model->num_vertices; ++i)
                for (int k = 0; k < 3; ++k)
                    shape.vertices.push_back(static_cast<float>(model->vertices[i][k]));
            for (int i = 0; i < model->num_tris; ++i)
                for (int k = 0; k < 3; ++k)
                    shape.triangles.push_back(static_cast<std::uint32_t>(model->tri_indices[i][k]));
            return true;
        }

        /// FCL's faces are [n, i_0 .. i_n-1, n, ...]; each face becomes a fan of triangles.
        void fromConvex(const fcl::Convexd& convex, ViewShape& shape)
        {
            shape.kind = "mesh";
            for (const fcl::Vector3d& v : convex.getVertices())
                for (int k = 0; k < 3; ++k)
                    shape.vertices.push_back(static_cast<float>(v[k]));
            const std::vector<int>& faces = convex.getFaces();
            std::size_t at = 0;
            for (int f = 0; f < convex.getFaceCount() && at < faces.size(); ++f)
            {
                const std::size_t n = static_cast<std::size_t>(faces[at]);
                for (std::size_t k = 2; k < n && at + k < faces.size(); ++k)
                {
                    shape.triangles.push_back(static_cast<std::uint32_t>(faces[at + 1]));
                    shape.triangles.push_back(static_cast<std::uint32_t>(faces[at + k]));
                    shape.triangles.push_back(static_cast<std::uint32_t>(faces[at + k + 1]));
                }
                at += n + 1;
            }
        }

        /// Cylinders, capsules and cones: a radius and a length along z.
        template <typename Shape>
        ViewShape alongZ(const char* kind, const fcl::CollisionGeometryd& geometry)
        {
            const auto& shape = static_cast<const Shape&>(geometry);
            return {kind, {shape.radius, shape.lz}, {}, {}};
        }
    }  // namespace

    ViewShape viewShape(const fcl::CollisionGeometryd& geometry)
    {
        ViewShape shape;
        switch (geometry.getNodeType())
        {
            case fcl::GEOM_BOX:
            {
                const auto& box = static_cast<const fcl::Boxd&>(geometry);
                return {"box", {box.side[0], box.side[1], box.side[2]}, {}, {}};
            }
            case fcl::GEOM_SPHERE:
                return {"sphere", {static_cast<const fcl::Sphered&>(geometry).radius}, {}, {}};
            case fcl::GEOM_CYLINDER:
                return alongZ<fcl::Cylinderd>("cylinder", geometry);
            case fcl::GEOM_CAPSULE:
                return alongZ<fcl::Capsuled>("capsule", geometry);
            case fcl::GEOM_CONE:
                return alongZ<fcl::Coned>("cone", geometry);
            case fcl::GEOM_ELLIPSOID:
            {
                const auto& e = static_cast<const fcl::Ellipsoidd&>(geometry);
                return {"ellipsoid", {e.radii[0], e.radii[1], e.radii[2]}, {}, {}};
            }
            case fcl::GEOM_CONVEX:
                fromConvex(static_cast<const fcl::Convexd&>(geometry), shape);
                return shape;
            default:
                break;
        }
        if (fromBvh<fcl::OBBRSSd>(geometry, shape) || fromBvh<fcl::OBBd>(geometry, shape) ||
            fromBvh<fcl::RSSd>(geometry, shape) || fromBvh<fcl::AABBd>(geometry, shape))
            return shape;
        // Planes, half-spaces, octrees: no finite drawable form here; their box (computed when the collision
        // object was made; infinite for planes, which the page leaves out) says where they are.
        const fcl::AABBd& box = geometry.aabb_local;
        shape.kind = "bounds";
        shape.size = {box.min_[0], box.min_[1], box.min_[2], box.max_[0], box.max_[1], box.max_[2]};
        return shape;
    }
}  // namespace ompl_mgs
