#pragma once
// Reading and writing MoveIt MotionPlanRequest YAML (group_name, start_state.joint_state, goal_constraints
// with joint or position + orientation constraints, allowed_planning_time, planner_id,
// num_planning_attempts). Same rules as SceneYaml.h: unused fields ignored, used fields checked, InputError
// naming file and field.

#include <ompl_mgs/scene/MotionPlanRequest.h>

#include <string>

namespace ompl_mgs
{
    /// Reads a request file. @throws InputError
    MotionPlanRequest readMotionPlanRequest(const std::string& path);
    /// Parses request YAML text; source names the text in error messages.
    MotionPlanRequest parseMotionPlanRequest(const std::string& text, const std::string& source);

    /// The request as YAML text that parseMotionPlanRequest reads back to an equal MotionPlanRequest.
    std::string motionPlanRequestToYaml(const MotionPlanRequest& request);
    /// @throws InputError when the file cannot be written
    void writeMotionPlanRequest(const MotionPlanRequest& request, const std::string& path);
}  // namespace ompl_mgs
