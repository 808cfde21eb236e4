#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/WorkspaceGoalField.h>

#include "RootSelectionSteps.h"

namespace ompl_mgs
{
    WorkspaceGoalField::WorkspaceGoalField(std::vector<WorkspaceObstacle> obstacles,
                                           WorkspaceGridSettings settings)
        : obstacles_(std::move(obstacles)), settings_(std::move(settings))
    {
        if (!(settings_.voxelSize > 0.0))
            throw InputError("WorkspaceGoalField: voxel size", "must be positive");
        if (!(settings_.inflation >= 0.0))
            throw InputError("WorkspaceGoalField: inflation", "must be >= 0");
        if (!settings_.bounds && !(settings_.reachRadius > 0.0))
            throw InputError("WorkspaceGoalField: bounds", "give bounds or a positive reach radius");
        requireObstacleGeometry(obstacles_, "WorkspaceGoalField");
    }

    const OccupancyGrid3D& WorkspaceGoalField::grid()
    {
        if (grid_)
            return *grid_;
        const auto begin = std::chrono::steady_clock::now();
        const double reach = settings_.reachRadius;
        const Eigen::AlignedBox3d box =
            settings_.bounds
                ? *settings_.bounds
                : Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-reach), Eigen::Vector3d::Constant(reach));
        grid_ = std::make_unique<OccupancyGrid3D>(box.min(), box.max(), settings_.voxelSize);
        if (!settings_.bounds)
        {
            // The end effector never leaves the reach sphere: closing the corners of the cube halves the BFS.
            const double limit = reach + settings_.voxelSize;
            for (std::size_t i = 0; i < grid_->cellCount(); ++i)
                if (grid_->centre(i).squaredNorm() > limit * limit)
                    grid_->setOccupied(i, true);
        }
        voxelizeObstacles(obstacles_, settings_.inflation, *grid_);
        gridSeconds_ = secondsSince(begin);
        return *grid_;
    }

    void WorkspaceGoalField::prepare(const std::vector<std::array<double, 3>>& goals)
    {
        prepareUntil(goals, {});
    }

    bool WorkspaceGoalField::prepareUntil(const std::vector<std::array<double, 3>>& goals,
                                          const std::function<bool()>& stop)
    {
        if (goals.empty())
            throw InputError("WorkspaceGoalField::prepare", "no goal position");
        if (stop && stop())
            return false;  // not even the grid: it is the slow part on a dense scene
        const OccupancyGrid3D& cells = grid();
        const auto begin = std::chrono::steady_clock::now();
        goal_ = Eigen::Vector3d(goals.front()[0], goals.front()[1], goals.front()[2]);
        goalCell_ = cells.index(cells.clampedCellOf(goal_));
        field_.reset();
        bfs_.reset();
        if (stop && stop())
            return false;
        bfs_ = std::make_unique<WorkspaceAttractors>(cells);
        std::shared_ptr<const WorkspaceDistanceField> field;
        // Depths only: the heuristic needs no attractors, root selection adds them (prepareFor).
        if (bfs_->computeBackward(goalCell_, stop, false))
            field = std::make_shared<WorkspaceDistanceField>(cells, *bfs_, stop);
        bfsSeconds_ = secondsSince(begin);
        if (!field || !field->complete())
        {
            bfs_.reset();  // stopped: nothing half-made is left for the next query to reuse
            return false;
        }
        field_ = std::move(field);
        return true;
    }

    bool WorkspaceGoalField::prepareFor(const Eigen::Vector3d& goal, const std::function<bool()>& stop)
    {
        const OccupancyGrid3D& cells = grid();
        if (!(field_ && cells.index(cells.clampedCellOf(goal)) == goalCell_) &&
            !prepareUntil({{goal.x(), goal.y(), goal.z()}}, stop))
            return false;
        goal_ = goal;
        return bfs_->computeAttractors(stop);
    }

    double WorkspaceGoalField::distance(const double xyz[3]) const
    {
        return field_ ? field_->distance(Eigen::Vector3d(xyz[0], xyz[1], xyz[2])) : 0.0;
    }
}  // namespace ompl_mgs
