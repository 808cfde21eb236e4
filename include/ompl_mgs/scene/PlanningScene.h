#pragma once
// A MoveIt planning scene as read from YAML: obstacles, extra fixed frames and the robot's state.
// Fields MoveIt has and planning here does not use (colours, padding, octomap, ...) are not kept.

#include <ompl_mgs/scene/JointState.h>
#include <ompl_mgs/scene/Pose.h>
#include <ompl_mgs/scene/SceneObject.h>

#include <string>
#include <vector>

namespace ompl_mgs
{
    /// A frame given by the scene (fixed_frame_transforms): childFrame's pose in parentFrame.
    struct FixedFrame
    {
        std::string parentFrame;
        std::string childFrame;
        Pose transform;

        bool operator==(const FixedFrame& other) const
        {
            return parentFrame == other.parentFrame && childFrame == other.childFrame &&
                   transform == other.transform;
        }
        bool operator!=(const FixedFrame& other) const { return !(*this == other); }
    };

    struct PlanningScene
    {
        std::string name;
        std::vector<FixedFrame> fixedFrames;
        JointState robotState;
        std::vector<SceneObject> objects;

        bool operator==(const PlanningScene& other) const
        {
            return name == other.name && fixedFrames == other.fixedFrames && robotState == other.robotState &&
                   objects == other.objects;
        }
        bool operator!=(const PlanningScene& other) const { return !(*this == other); }
    };
}  // namespace ompl_mgs
