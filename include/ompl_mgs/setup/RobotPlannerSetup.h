#pragma once
// What a robot model and a scene add to a planner that only knows an OMPL SpaceInformation:
//  - every lattice planner (WAStar, FocalSearch, MGS) gets the end-effector position of its states, so
//  FOCAL's
//    h-hat is the task-space distance and short primitives switch on near start and goal in task space;
//  - MGS gets two root selectors installed: hand retreats from the goal (RetreatRootSelector, selected: its
//    default on a robot) and workspace attractors (paper, Algorithm 2, root_selection=workspace), on a grid
//    over the obstacles within reach and the start and goal end-effector positions (plus a 0.3 m margin);
//    root_selection "goal" / "none" / "fixed" still override them;
//  - OMPL's planners are left as they are.
// mgs_plan and mgs_benchmark call this for every planner they make; library users with a ProblemContext may
// too.

#include <ompl/base/Planner.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <string>

namespace ompl_mgs
{
    /// The workspace grid's voxel size when RobotPlannerOptions::voxelSize is not set: the paper's appendix
    /// values, 2 cm for an arm on a fixed base (ARM_VOXEL_SIZE) and 5 cm with a mobile base
    /// (MOBILE_VOXEL_SIZE). Measured on our scenarios (docs/mgs.md, "The workspace grid's voxel size"): on
    /// the Panda 2 cm solves more cage queries than 5 cm (15 against 11 of 20) for about 0.1 s more
    /// heuristic time per query; with a base the grid spans the room and 2 cm costs seconds per query.
    double defaultWorkspaceVoxelSize(const RobotModel& robot, const PlanningGroup& group);
    /// A mobile base's floor distance: the cost factor of a step closer to an obstacle than the base's
    /// circumscribed radius (FloorFieldSettings::nearFactor; docs/mgs.md, "The floor's height band").
    constexpr double FLOOR_NEAR_FACTOR = 3.0;

    struct RobotPlannerOptions
    {
        /// The end-effector link; "" = the group's tip link.
        std::string endEffectorLink;
        /// Workspace voxel size; <= 0 picks defaultWorkspaceVoxelSize().
        double voxelSize{0.0};
        /// Install the robot's root selectors in MGS: hand retreats (root_selection=retreat) and workspace
        /// attractors (root_selection=workspace).
        bool robotRootSelectors{true};
        /// MGS's root selection after set-up (a parameter given later overrides it). "retreat", the goal
        /// and its hand retreat, solved the most on our scenarios; the paper's "workspace" attractors and
        /// the goal alone fewer (docs/mgs.md, "Retreat roots").
        std::string rootSelection{"retreat"};
    };

    /// Configures planner for context's robot and scene (see above). Returns true when the planner is one of
    /// ours and was configured. Throws InputError for an unknown end-effector link.
    bool configurePlannerForRobot(ompl::base::Planner& planner, const ProblemContext& context,
                                  const RobotPlannerOptions& options = RobotPlannerOptions());
}  // namespace ompl_mgs
