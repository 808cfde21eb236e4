#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/PlanarRootSelector.h>

#include <algorithm>
#include <chrono>

#include "RootSelectionSteps.h"

ompl_mgs::PlanarRootSelector::PlanarRootSelector(std::vector<WorkspaceObstacle> obstacles,
                                                 PlanarRootSettings settings)
    : obstacles_(std::move(obstacles)), settings_(std::move(settings))
{
    if (!(settings_.cellSize > 0.0))
        throw InputError("PlanarRootSelector: cell size", "must be positive");
    if (!(settings_.inflation >= 0.0))
        throw InputError("PlanarRootSelector: inflation", "must be >= 0");
    if (!(settings_.zMax > settings_.zMin))
        throw InputError("PlanarRootSelector: height band", "zMax must exceed zMin");
    if (!(settings_.padding >= 0.0))
        throw InputError("PlanarRootSelector: padding", "must be >= 0");
    requireObstacleGeometry(obstacles_, "PlanarRootSelector");
}

void ompl_mgs::PlanarRootSelector::buildGrid(const Eigen::Vector2d& start, const Eigen::Vector2d& goal)
{
    Eigen::AlignedBox2d box;
    if (settings_.bounds)
        box = *settings_.bounds;
    else
    {
        box.extend(start);
        box.extend(goal);
        for (const WorkspaceObstacle& obstacle : obstacles_)
        {
            const Eigen::AlignedBox3d aabb = worldAabb(obstacle);
            if (aabb.max().z() < settings_.zMin || aabb.min().z() > settings_.zMax)
                continue;
            box.extend(aabb.min().head<2>());
            box.extend(aabb.max().head<2>());
        }
        box.min().array() -= settings_.padding + settings_.cellSize;
        box.max().array() += settings_.padding + settings_.cellSize;
    }
    // The grid depends on the query only through the default bounds: keep it while they do not change.
    if (grid_ && gridBox_.isApprox(box, 0.0))
        return;
    grid_ = std::make_unique<OccupancyGrid2D>(box.min(), box.max(), settings_.cellSize);
    gridBox_ = box;
    voxelizeObstacles(obstacles_, settings_.inflation, settings_.zMin, settings_.zMax, *grid_);
}

std::vector<ompl::base::ScopedState<>> ompl_mgs::PlanarRootSelector::selectRoots(const RootRequest& request)
{
    const auto begin = std::chrono::steady_clock::now();
    RootSelectionStats stats;
    std::vector<ompl::base::ScopedState<>> roots = startWithGoalRoots(request, "PlanarRootSelector", stats);
    const ompl::base::SpaceInformationPtr& si = request.si;
    const ompl::base::StateSpacePtr& space = si->getStateSpace();
    records_.clear();

    const std::vector<const ompl::base::State*> goals = goalStatesOf(request);
    if (goals.empty())
    {
        OMPL_WARN("PlanarRootSelector: the goal has no goal state; only goal roots are used");
        finishStats(stats, roots.size(), begin);
        stats_ = stats;
        return roots;
    }
    std::vector<double> startReals, goalReals;
    space->copyToReals(startReals, request.start);
    space->copyToReals(goalReals, goals.front());
    const unsigned int largest = std::max({settings_.xIndex, settings_.yIndex, settings_.thetaIndex});
    if (largest >= startReals.size())
        throw InputError("PlanarRootSelector: x/y/theta indices",
                         "index " + std::to_string(largest) + " is beyond the space's " +
                             std::to_string(startReals.size()) + " values");
    const Eigen::Vector2d startXy(startReals[settings_.xIndex], startReals[settings_.yIndex]);
    const Eigen::Vector2d goalXy(goalReals[settings_.xIndex], goalReals[settings_.yIndex]);

    if (stopRequested(request, stats))
    {
        finishStats(stats, roots.size(), begin);
        stats_ = stats;
        return roots;
    }
    const auto gridBegin = std::chrono::steady_clock::now();
    const bool hadGrid = static_cast<bool>(grid_);
    buildGrid(startXy, goalXy);
    stats.gridSeconds = secondsSince(gridBegin);
    if (hadGrid && settings_.bounds)
        stats.gridSeconds = 0.0;
    const OccupancyGrid2D& grid = *grid_;

    const auto bfsBegin = std::chrono::steady_clock::now();
    WorkspaceAttractors field(grid);
    field.computeBackward(grid.index(grid.clampedCellOf(goalXy)));
    const AttractorOrder order = orderAttractors(field, grid.index(grid.clampedCellOf(startXy)),
                                                 settings_.forwardAttractors, !roots.empty());
    stats.bfsSeconds = secondsSince(bfsBegin);
    stats.attractorsFound = order.cells.size();
    stats.forwardAttractors = order.forwardCount();

    const auto mapBegin = std::chrono::steady_clock::now();
    RootCandidates candidates;
    ompl::base::ScopedState<> state(space);
    std::vector<double> reals = startReals;
    for (std::size_t k = 0; k < order.cells.size() && !stopRequested(request, stats); ++k)
    {
        const std::size_t cell = order.cells[k];
        const Eigen::Vector2d xy = grid.centre(cell);
        Record record{cell, xy, (xy - startXy).norm() <= (xy - goalXy).norm(), false, false};
        reals = startReals;
        reals[settings_.xIndex] = xy.x();
        reals[settings_.yIndex] = xy.y();
        reals[settings_.thetaIndex] =
            record.thetaFromStart ? startReals[settings_.thetaIndex] : goalReals[settings_.thetaIndex];
        space->copyFromReals(state.get(), reals);
        record.valid = si->satisfiesBounds(state.get()) && si->isValid(state.get());
        if (record.valid)
            candidates.add(state, Eigen::Vector3d(xy.x(), xy.y(), 0.0), records_.size());
        else
            ++stats.invalidConfigurations;
        records_.push_back(record);
    }
    stats.ikSeconds = secondsSince(mapBegin);
    stats.attractorsValid = candidates.size();

    for (std::size_t record : candidates.appendWithinBudget(roots, request.maxRoots, settings_.kMeansSeed))
        records_[record].root = true;
    finishStats(stats, roots.size(), begin);
    stats_ = stats;
    return roots;
}
