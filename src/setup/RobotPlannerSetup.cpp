#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/robot/PlanarBase.h>
#include <ompl_mgs/roots/EndEffectorPositionProvider.h>
#include <ompl_mgs/roots/FloorDistanceField.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/RetreatRootSelector.h>
#include <ompl_mgs/roots/WorkspaceGoalField.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/scene/PoseGoal.h>
#include <ompl_mgs/setup/RobotPlannerSetup.h>

namespace ompl_mgs
{
    namespace
    {

        /// The part of the workspace worth a grid: the obstacles within reach, the start and the goal
        /// end-effector positions, all grown by a margin for detours, clipped to the reach box. Cells away
        /// from every obstacle never hold an attractor (the BFS wavefront only branches at obstacles), so the
        /// grid need not cover the whole reach sphere: on a Panda shelf scene this is about a tenth of its
        /// cells, which is what makes the paper's 2 cm voxels affordable.
        Eigen::AlignedBox3d taskBounds(const ProblemContext& context, const EndEffectorPositionProvider& ee,
                                       const std::vector<WorkspaceObstacle>& obstacles,
                                       const std::string& tip)
        {
            constexpr double margin = 0.3;
            const double reach = context.robot->reachRadius(tip);
            const Eigen::AlignedBox3d reachBox(Eigen::Vector3d::Constant(-reach),
                                               Eigen::Vector3d::Constant(reach));
            Eigen::AlignedBox3d box;  // empty
            for (const WorkspaceObstacle& obstacle : obstacles)
            {
                const Eigen::AlignedBox3d clipped = worldAabb(obstacle).intersection(reachBox);
                if (!clipped.isEmpty())
                    box.extend(clipped);
            }
            box.extend(ee(context.start.get()));
            for (const auto& goal : context.jointGoals)
                box.extend(ee(goal.get()));
            for (std::size_t i : context.poseGoalIndices)
                box.extend(PoseGoal::regionFromConstraints(context.request.goals[i], *context.robot,
                                                           context.startPositions,
                                                           context.requestFile + ": goal_constraints")
                               .regionPose.translation());
            box.min().array() -= margin;
            box.max().array() += margin;
            return box.intersection(reachBox);
        }

        /// The floor a mobile base may need: the obstacles, the start and the goal base positions, grown by a
        /// metre for detours, within the base's joint limits.
        Eigen::AlignedBox2d floorBounds(const ProblemContext& context, const PlanarBase& base,
                                        const std::vector<WorkspaceObstacle>& obstacles)
        {
            constexpr double margin = 1.0;
            Eigen::AlignedBox2d box;
            for (const WorkspaceObstacle& obstacle : obstacles)
            {
                const Eigen::AlignedBox3d aabb = worldAabb(obstacle);
                box.extend(aabb.min().head<2>());
                box.extend(aabb.max().head<2>());
            }
            std::vector<double> values;
            const auto addState = [&](const ompl::base::State* state)
            {
                context.space->copyToReals(values, state);
                box.extend(Eigen::Vector2d(values[static_cast<std::size_t>(base.xVariable)],
                                           values[static_cast<std::size_t>(base.yVariable)]));
            };
            addState(context.start.get());
            for (const auto& goal : context.jointGoals)
                addState(goal.get());
            box.min().array() -= margin;
            box.max().array() += margin;
            const Eigen::AlignedBox2d limits(Eigen::Vector2d(base.xLower, base.yLower),
                                             Eigen::Vector2d(base.xUpper, base.yUpper));
            return box.intersection(limits);
        }
    }  // namespace

    double defaultWorkspaceVoxelSize(const RobotModel& robot, const PlanningGroup& group)
    {
        return findPlanarBase(robot, group) ? MOBILE_VOXEL_SIZE : ARM_VOXEL_SIZE;
    }

    bool configurePlannerForRobot(ompl::base::Planner& planner, const ProblemContext& context,
                                  const RobotPlannerOptions& options)
    {
        auto* lattice = dynamic_cast<LatticePlannerBase*>(&planner);
        if (lattice == nullptr)
            return false;
        const std::string& tip =
            options.endEffectorLink.empty() ? context.group.tipLink : options.endEffectorLink;
        if (context.robot->linkIndex(tip) < 0)
            throw InputError("end-effector link",
                             "unknown link '" + tip + "' in robot '" + context.robot->name() + "'");

        GroupStateMapping mapping(context.robot, context.group, context.startPositions);
        // One provider per planner: it keeps FK scratch buffers (not shareable between threads).
        const auto ee = std::make_shared<EndEffectorPositionProvider>(context.robot, context.group, mapping,
                                                                      context.space, tip);
        lattice->setTaskSpaceProvider(ee);

        // One workspace grid and goal BFS for the "bfs" heuristics and workspace root selection.
        std::vector<WorkspaceObstacle> obstacles = workspaceObstacles(*context.world);
        WorkspaceGridSettings grid;
        grid.voxelSize = options.voxelSize > 0.0 ? options.voxelSize
                                               : defaultWorkspaceVoxelSize(*context.robot, context.group);
        grid.bounds = taskBounds(context, *ee, obstacles, tip);
        const auto field = std::make_shared<WorkspaceGoalField>(std::move(obstacles), grid);
        lattice->setWorkspaceDistance(field);

        // A mobile base: FOCAL's joint terms take its way around obstacles on the floor.
        if (const std::optional<PlanarBase> base = findPlanarBase(*context.robot, context.group);
            base && base->zMax > base->zMin)
        {
            FloorFieldSettings floor;
            floor.cellSize = grid.voxelSize;
            floor.inflation = base->inscribedRadius;
            floor.zMin = base->zMin;
            // Up to the top of the robot as it starts, not only of the base: a table top under a raised arm
            // blocks the base's way there (docs/mgs.md, "The floor's height band").
            floor.zMax = std::max(base->zMax, robotTop(*context.robot, context.startPositions));
            const std::vector<WorkspaceObstacle> floorObstacles = workspaceObstacles(*context.world);
            floor.bounds = floorBounds(context, *base, floorObstacles);
            // The same floor with steps inside the base's turning circle dearer, for "joint_clear".
            FloorFieldSettings clear = floor;
            clear.clearance = base->circumscribedRadius;
            clear.nearFactor = FLOOR_NEAR_FACTOR;
            if (!floor.bounds.isEmpty())
                lattice->setPlanarBase(std::make_shared<FloorDistanceField>(floorObstacles, floor),
                                       PlanarBaseDims{base->xVariable, base->yVariable},
                                       std::make_shared<FloorDistanceField>(floorObstacles, clear));
        }

        auto* mgs = dynamic_cast<MGS*>(&planner);
        if (mgs != nullptr && options.robotRootSelectors)
        {
            WorkspaceRootSettings settings;
            settings.voxelSize = grid.voxelSize;
            settings.bounds = grid.bounds;
            mgs->addRootSelector(std::make_shared<WorkspaceRootSelector>(context.robot, context.group,
                                                                         mapping, field, settings, tip));
            mgs->addRootSelector(std::make_shared<RetreatRootSelector>(context.robot, context.group, mapping,
                                                                       RetreatRootSettings(), tip));
            mgs->setRootSelection(options.rootSelection);
        }
        return true;
    }
}  // namespace ompl_mgs
