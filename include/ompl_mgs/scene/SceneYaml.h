#pragma once
// Reading and writing MoveIt PlanningScene YAML (the format of MoveIt's scene files as written by
// MotionBenchMaker and robowflex: world.collision_objects, robot_state.joint_state, fixed_frame_transforms).
// Fields that planning does not use are ignored; fields it uses are checked (type, count, finite numbers),
// and every problem throws InputError naming the file and the field, e.g.
// "scene0001.yaml: world.collision_objects[2].primitives[0].dimensions: box needs 3 dimensions, got 2".

#include <ompl_mgs/scene/PlanningScene.h>

#include <string>

namespace ompl_mgs
{
    /// Reads a scene file. @throws InputError (missing file, malformed YAML, bad field)
    PlanningScene readPlanningScene(const std::string& path);
    /// Parses scene YAML text; source names the text in error messages.
    PlanningScene parsePlanningScene(const std::string& text, const std::string& source);

    /// The scene as YAML text that parsePlanningScene reads back to an equal PlanningScene.
    std::string planningSceneToYaml(const PlanningScene& scene);
    /// Writes planningSceneToYaml(scene) to path. @throws InputError when the file cannot be written
    void writePlanningScene(const PlanningScene& scene, const std::string& path);
}  // namespace ompl_mgs
