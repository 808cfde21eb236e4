#pragma once
// Workspace-aware root selection (paper: Algorithm 2; appendix "Root Selection").
//
// 1. Occupancy grid of the end effector's workspace and the backward BFS (WorkspaceGoalField, shared with the
//    workspace heuristic so that a query runs the BFS once): voxelSize cells over the given bounds or the
//    root link's origin +- RobotModel::reachRadius(tip), obstacles inflated by `inflation`.
// 2. Goal end-effector position: FK of the first goal state, or a PoseGoal's target position.
// 3. Backward BFS from the goal cell and forward rollout from the start's end-effector cell
//    (WorkspaceAttractors). Attractors: the backward ones in discovery order, then the forward ones not among
//    them. The goal cell itself (always a forward attractor) is dropped when a goal state is already a root.
// 4. Each attractor's cell centre is mapped to a configuration by differential IK (position only) seeded with
//    the configuration of the previous attractor that mapped (the first seed is the start); an attractor is
//    discarded when IK fails or the configuration is invalid (si->isValid).
// 5. Roots: the valid goal states first (GoalRootSelector), then the mapped attractors; when they exceed the
//    budget, k-means in workspace picks budget representatives (WorkspaceKMeans), kept in attractor order.
//
// The distance field of the last selection (BFS depths) is available for the workspace heuristic, and the
// counts and times of each stage in lastStats().

#include <ompl_mgs/robot/DifferentialIK.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/RootSelector.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>
#include <ompl_mgs/roots/WorkspaceDistanceField.h>
#include <ompl_mgs/roots/WorkspaceGoalField.h>
#include <ompl_mgs/scene/CollisionWorld.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct WorkspaceRootSettings
    {
        double voxelSize{ARM_VOXEL_SIZE};
        double inflation{DEFAULT_INFLATION};
        /// Workspace bounds of the grid; empty = root link origin +- reach radius of the tip link.
        std::optional<Eigen::AlignedBox3d> bounds;
        std::uint32_t kMeansSeed{1};
        DifferentialIKOptions ik;
        /// Add the forward attractors (paper: yes); off gives the backward ones only.
        bool forwardAttractors{true};
    };

    /// One attractor of the last selection and what became of it.
    struct AttractorRecord
    {
        std::size_t cell;
        Eigen::Vector3d position;  ///< cell centre
        bool forward;              ///< collected by the forward rollout (not a backward attractor)
        bool ikSucceeded;
        bool valid;  ///< IK succeeded and the configuration is valid
        bool root;   ///< handed out as a root
    };

    /// The obstacles of a collision world, for the voxeliser.
    std::vector<WorkspaceObstacle> workspaceObstacles(const CollisionWorld& world);

    class WorkspaceRootSelector : public RootSelector
    {
      public:
        /// mapping: between the group's states and full positions (joints outside the group at their start
        /// values). tipLink "" = the group's tip. Throws InputError for an unknown link or bad settings.
        WorkspaceRootSelector(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                              GroupStateMapping mapping, std::vector<WorkspaceObstacle> obstacles,
                              WorkspaceRootSettings settings = WorkspaceRootSettings(),
                              const std::string& tipLink = "",
                              const Eigen::Vector3d& pointInTip = Eigen::Vector3d::Zero());
        /// The same over a shared field (its grid settings replace voxelSize, inflation and bounds).
        WorkspaceRootSelector(std::shared_ptr<const RobotModel> model, const PlanningGroup& group,
                              GroupStateMapping mapping, std::shared_ptr<WorkspaceGoalField> field,
                              WorkspaceRootSettings settings = WorkspaceRootSettings(),
                              const std::string& tipLink = "",
                              const Eigen::Vector3d& pointInTip = Eigen::Vector3d::Zero());

        std::string name() const override { return "workspace"; }
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;

        /// The occupancy grid (built on the first selectRoots() call, or by this call).
        const OccupancyGrid3D& grid() { return field_->grid(); }
        /// Seconds spent building the grid (once).
        double gridSeconds() const { return field_->gridSeconds(); }
        /// Attractors of the last selection.
        const std::vector<AttractorRecord>& attractors() const { return records_; }
        /// BFS distance field of the last selection (null before the first).
        std::shared_ptr<const WorkspaceDistanceField> distanceField() const
        {
            return field_->distanceField();
        }
        /// The backward BFS of the last selection (null before the first).
        const WorkspaceAttractors* attractorField() const { return field_->attractors(); }
        /// Goal end-effector position of the last selection.
        const Eigen::Vector3d& goalPosition() const { return goalPosition_; }
        /// The grid and BFS (shared with the workspace heuristic).
        const std::shared_ptr<WorkspaceGoalField>& goalField() const { return field_; }
        const WorkspaceRootSettings& settings() const { return settings_; }

      private:
        std::shared_ptr<const RobotModel> model_;
        PlanningGroup group_;
        GroupStateMapping mapping_;
        WorkspaceRootSettings settings_;
        std::string tipLink_;
        Eigen::Vector3d pointInTip_;
        DifferentialIK ik_;
        std::shared_ptr<WorkspaceGoalField> field_;
        std::vector<AttractorRecord> records_;
        Eigen::Vector3d goalPosition_{Eigen::Vector3d::Zero()};
    };
}  // namespace ompl_mgs
