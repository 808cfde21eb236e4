#include <ompl_mgs/planners/RobotPlannerSetup.h>

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/TaskSpaceHeuristics.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>

namespace ompl_mgs
{
    namespace
    {
        /// A mobile manipulator's group moves its base along prismatic joints; its workspace is far larger.
        bool movesPrismaticJoint(const RobotModel& model, const PlanningGroup& group)
        {
            for (const std::string& name : group.jointNames)
            {
                const int j = model.jointIndex(name);
                if (j >= 0 && model.joint(static_cast<std::size_t>(j)).type == JointType::Prismatic)
                    return true;
            }
            return false;
        }
    }  // namespace

    bool configurePlannerForRobot(ompl::base::Planner& planner, const ProblemContext& context,
                                  const RobotPlannerOptions& options)
    {
        auto* lattice = dynamic_cast<LatticePlannerBase*>(&planner);
        if (lattice == nullptr)
            return false;
        const std::string& tip = options.endEffectorLink.empty() ? context.group.tipLink : options.endEffectorLink;
        if (context.robot->linkIndex(tip) < 0)
            throw InputError("end-effector link", "unknown link '" + tip + "' in robot '" + context.robot->name() + "'");

        GroupStateMapping mapping(context.robot, context.group, context.startPositions);
        // One provider per planner: it keeps FK scratch buffers (not shareable between threads).
        lattice->setTaskSpaceProvider(
            std::make_shared<EndEffectorPositionProvider>(context.robot, context.group, mapping, context.space, tip));

        auto* mgs = dynamic_cast<MGS*>(&planner);
        if (mgs != nullptr && options.workspaceRoots)
        {
            WorkspaceRootSettings settings;
            settings.voxelSize = options.voxelSize > 0.0 ? options.voxelSize
                                 : movesPrismaticJoint(*context.robot, context.group) ? MOBILE_VOXEL_SIZE
                                                                                       : ARM_VOXEL_SIZE;
            mgs->setRootSelector(std::make_shared<WorkspaceRootSelector>(
                context.robot, context.group, mapping, workspaceObstacles(*context.world), settings, tip));
        }
        return true;
    }
}  // namespace ompl_mgs
