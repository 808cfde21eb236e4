#pragma once
// The obstacles of a scene as FCL collision objects in one broadphase manager (dynamic AABB tree).
// Immutable once built, so any number of threads may query it at once (FCL's manager queries are const).

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl_mgs/robot/PackageResolver.h>
#include <ompl_mgs/scene/PlanningScene.h>

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class CollisionWorld
    {
      public:
        /// One rigid shape of the world, placed in the planning frame.
        struct Body
        {
            std::string objectId;     ///< the scene object it belongs to (named in collision reports)
            std::string description;  ///< e.g. "box 0.1 x 0.2 x 0.3", "mesh shelf.stl"
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
        };

        /// The pose of a named frame in the planning frame, or nullopt when the frame is unknown.
        /// ProblemContext answers it with the robot's links (at the start state).
        using FrameLookup = std::function<std::optional<Eigen::Isometry3d>(const std::string& frame)>;

        /// An empty world.
        CollisionWorld();
        explicit CollisionWorld(std::vector<Body> bodies);
        ~CollisionWorld();
        CollisionWorld(const CollisionWorld&) = delete;
        CollisionWorld& operator=(const CollisionWorld&) = delete;

        /// Builds the world of a scene. Frames are resolved in this order: "" (the planning frame), the
        /// scene's fixed frames, then frames. Mesh files are resolved through packages, relative paths
        /// against the scene file's folder. sceneFile names the file in errors. @throws InputError (unknown
        /// frame, mesh not found or unreadable, degenerate inline mesh)
        static std::shared_ptr<const CollisionWorld> fromScene(const PlanningScene& scene,
                                                               const std::string& sceneFile,
                                                               const FrameLookup& frames,
                                                               const PackageResolver& packages);

        /// FCL geometry of a solid primitive (MoveIt's dimension order: cylinder and cone are height,
        /// radius).
        static std::shared_ptr<fcl::CollisionGeometryd> makePrimitive(const SolidPrimitive& primitive);
        /// FCL geometry (a BVH of OBBRSS) of an inline mesh, scaled. @throws InputError(where, ...) when
        /// empty
        static std::shared_ptr<fcl::CollisionGeometryd> makeInlineMesh(const MeshShape& mesh,
                                                                       const std::string& where);

        std::size_t bodyCount() const { return bodies_.size(); }
        const Body& body(std::size_t i) const { return bodies_[i]; }
        /// Index of a body from its FCL object (as handed to broadphase callbacks), -1 if not one of ours.
        int bodyIndex(const fcl::CollisionObjectd* object) const;

        const fcl::DynamicAABBTreeCollisionManagerd& manager() const { return manager_; }
        /// The placed FCL object of body i (its AABB computed).
        const fcl::CollisionObjectd& object(std::size_t i) const { return *objects_[i]; }

      private:
        std::vector<Body> bodies_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;  ///< one per body, same order
        fcl::DynamicAABBTreeCollisionManagerd manager_;
    };
}  // namespace ompl_mgs
