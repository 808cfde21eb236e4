#pragma once
// Internal to the scene module: what a link the group moves is checked as against the world with padding p,
// shared by the FCL path and the cover path of RobotValidityChecker so that both test the same geometry.
// - Primitives grow: box sides + 2p (each face p out), sphere and capsule radius + p, cylinder radius + p and
//   length + 2p. The grown shape contains every point within p of the shape.
// - Meshes (and any other shape) become the fine spheres of their cover (SphereCover.h), each grown by p: the
//   spheres hold every triangle, so the grown ones hold every point within p of the mesh.

#include <fcl/geometry/collision_geometry.h>
#include <ompl_mgs/robot/SphereCover.h>

#include <memory>
#include <vector>

namespace ompl_mgs
{
    /// The shape grown by p, or null when the shape is not a primitive that grows exactly.
    std::shared_ptr<fcl::CollisionGeometryd> grownPrimitive(const fcl::CollisionGeometryd& shape, double p);

    /// The spheres a non-primitive shape is checked as with padding p (in the shape's frame).
    std::vector<CoverSphere> paddedSpheres(const BodyCover& cover, double p);
}  // namespace ompl_mgs
