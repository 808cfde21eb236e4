#pragma once
// One obstacle of a planning scene (MoveIt's moveit_msgs/CollisionObject, world part only).

#include <ompl_mgs/scene/MeshShape.h>
#include <ompl_mgs/scene/Pose.h>
#include <ompl_mgs/scene/SolidPrimitive.h>

#include <string>
#include <vector>

namespace ompl_mgs
{
    struct SceneObject
    {
        std::string id;
        /// The frame the poses are given in: empty or the planning frame, a robot link, or a fixed frame of
        /// the scene (PlanningScene::fixedFrames).
        std::string frameId;
        /// The object's own pose in frameId; shape poses are relative to it (identity when the file has
        /// none).
        Pose pose;
        std::vector<SolidPrimitive> primitives;
        std::vector<Pose> primitivePoses;  ///< one per primitive
        std::vector<MeshShape> meshes;
        std::vector<Pose> meshPoses;  ///< one per mesh

        bool operator==(const SceneObject& other) const
        {
            return id == other.id && frameId == other.frameId && pose == other.pose &&
                   primitives == other.primitives && primitivePoses == other.primitivePoses &&
                   meshes == other.meshes && meshPoses == other.meshPoses;
        }
        bool operator!=(const SceneObject& other) const { return !(*this == other); }
    };
}  // namespace ompl_mgs
