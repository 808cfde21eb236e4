#pragma once
// One collision shape as the plan view draws it, read from the FCL geometry the collision checker uses (so
// the picture is what was checked): primitives by their dimensions, meshes (BVH models, convex shapes) by
// their triangles, anything else by its bounding box.

#include <fcl/geometry/collision_geometry.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct ViewShape
    {
        /// "box" (size: x, y, z), "sphere" (radius), "cylinder", "capsule", "cone" (radius, length; along
        /// z, centred, as FCL), "ellipsoid" (radii), "mesh" (vertices, triangles), "bounds" (the local AABB's
        /// min xyz and max xyz, for geometry without a drawable form: planes, half-spaces, octrees).
        std::string kind;
        std::vector<double> size;
        std::vector<float> vertices;           ///< mesh: x y z per vertex
        std::vector<std::uint32_t> triangles;  ///< mesh: three vertex indices per triangle

        bool operator==(const ViewShape& o) const
        {
            return kind == o.kind && size == o.size && vertices == o.vertices && triangles == o.triangles;
        }
    };

    /// The view of an FCL geometry (see ViewShape::kind).
    ViewShape viewShape(const fcl::CollisionGeometryd& geometry);
}  // namespace ompl_mgs
