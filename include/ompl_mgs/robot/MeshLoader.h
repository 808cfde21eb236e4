#pragma once
// Reads triangle meshes (STL, DAE, OBJ and whatever else assimp reads) into FCL collision geometry.

#include <fcl/geometry/collision_geometry.h>
#include <fcl/math/triangle.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// Loads every mesh of the file at path (node transforms applied, Collada up-axis ignored as RViz does),
    /// scales it per axis and returns an fcl::BVHModel<fcl::OBBRSSd>.
    /// Throws InputError(where, ...) naming the path when the file is missing, unreadable or has no
    /// triangles.
    std::shared_ptr<fcl::CollisionGeometryd> loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                                                      const std::string& where);

    /// The FCL geometry of triangles over points (indices checked by the caller): an fcl::BVHModel<OBBRSSd>
    /// with its local AABB, the one form every mesh of the project (robot links, world objects) takes.
    std::shared_ptr<fcl::CollisionGeometryd> makeMeshModel(const std::vector<fcl::Vector3d>& points,
                                                           const std::vector<fcl::Triangle>& triangles);
}  // namespace ompl_mgs
