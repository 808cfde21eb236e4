#pragma once
// A mesh in a scene: either a file (path or package:// resource, with a scale) or MoveIt's inline
// shape_msgs/Mesh (vertices and triangles).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct MeshShape
    {
        /// Mesh file: an absolute path, a path relative to the scene file, or package://NAME/... .
        /// Empty for an inline mesh.
        std::string resource;
        Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
        /// Inline mesh (used when resource is empty).
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<unsigned int, 3>> triangles;

        bool isInline() const { return resource.empty(); }

        bool operator==(const MeshShape& other) const
        {
            return resource == other.resource && scale == other.scale && vertices == other.vertices &&
                   triangles == other.triangles;
        }
        bool operator!=(const MeshShape& other) const { return !(*this == other); }
    };
}  // namespace ompl_mgs
