#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/scene/PoseGoal.h>

#include <chrono>

#include "RootSelectionSteps.h"

std::vector<ompl_mgs::WorkspaceObstacle> ompl_mgs::workspaceObstacles(const CollisionWorld& world)
{
    std::vector<WorkspaceObstacle> obstacles;
    obstacles.reserve(world.bodyCount());
    for (std::size_t i = 0; i < world.bodyCount(); ++i)
        obstacles.push_back(WorkspaceObstacle{world.body(i).geometry, world.body(i).pose});
    return obstacles;
}

namespace
{
    std::shared_ptr<ompl_mgs::WorkspaceGoalField> makeField(
        const ompl_mgs::RobotModel& model, std::vector<ompl_mgs::WorkspaceObstacle> obstacles,
        const ompl_mgs::WorkspaceRootSettings& settings, const std::string& tipLink)
    {
        ompl_mgs::WorkspaceGridSettings grid;
        grid.voxelSize = settings.voxelSize;
        grid.inflation = settings.inflation;
        grid.bounds = settings.bounds;
        // The root link sits at the origin of the planning frame (RobotModel's FK convention).
        grid.reachRadius = model.reachRadius(tipLink);
        return std::make_shared<ompl_mgs::WorkspaceGoalField>(std::move(obstacles), grid);
    }
}  // namespace

ompl_mgs::WorkspaceRootSelector::WorkspaceRootSelector(std::shared_ptr<const RobotModel> model,
                                                       const PlanningGroup& group, GroupStateMapping mapping,
                                                       std::vector<WorkspaceObstacle> obstacles,
                                                       WorkspaceRootSettings settings,
                                                       const std::string& tipLink,
                                                       const Eigen::Vector3d& pointInTip)
    : WorkspaceRootSelector(
          model, group, std::move(mapping),
          makeField(*model, std::move(obstacles), settings, tipLink.empty() ? group.tipLink : tipLink),
          settings, tipLink, pointInTip)
{
}

ompl_mgs::WorkspaceRootSelector::WorkspaceRootSelector(std::shared_ptr<const RobotModel> model,
                                                       const PlanningGroup& group, GroupStateMapping mapping,
                                                       std::shared_ptr<WorkspaceGoalField> field,
                                                       WorkspaceRootSettings settings,
                                                       const std::string& tipLink,
                                                       const Eigen::Vector3d& pointInTip)
    : model_(std::move(model)),
      group_(group),
      mapping_(std::move(mapping)),
      settings_(std::move(settings)),
      tipLink_(tipLink.empty() ? group.tipLink : tipLink),
      pointInTip_(pointInTip),
      ik_(model_, group, tipLink_, pointInTip, settings_.ik),
      field_(std::move(field))
{
    if (!field_)
        throw InputError("WorkspaceRootSelector: field", "null workspace field");
}

std::vector<ompl::base::ScopedState<>> ompl_mgs::WorkspaceRootSelector::selectRoots(
    const RootRequest& request)
{
    const auto begin = std::chrono::steady_clock::now();
    // Goal states first (Algorithm 2, line 1).
    RootSelectionStats stats;
    std::vector<ompl::base::ScopedState<>> roots =
        startWithGoalRoots(request, "WorkspaceRootSelector", stats);
    const ompl::base::SpaceInformationPtr& si = request.si;
    const ompl::base::StateSpace& space = *si->getStateSpace();
    records_.clear();

    // The goal end-effector position.
    const std::vector<const ompl::base::State*> goalStates = goalStatesOf(request);
    std::vector<double> positions(model_->variableCount());
    bool haveGoal = false;
    if (!goalStates.empty())
    {
        mapping_.toFull(space, goalStates.front(), positions.data());
        goalPosition_ = ik_.controlledPose(positions.data()).translation();
        haveGoal = true;
    }
    else if (const auto* pose = dynamic_cast<const PoseGoal*>(request.goal))
    {
        if (pose->region().shape != PoseGoalRegion::Shape::Unconstrained)
        {
            goalPosition_ = pose->targetPosition();
            haveGoal = true;
        }
    }
    if (!haveGoal)
        OMPL_WARN("WorkspaceRootSelector: the goal gives no end-effector position; only goal roots are used");
    // Out of time before the grid (built on first use) or the BFS: the goal roots alone.
    if (!haveGoal || stopRequested(request, stats))
    {
        finishStats(stats, roots.size(), begin);
        stats_ = stats;
        return roots;
    }

    const bool gridCached = field_->prepared() || field_->gridSeconds() > 0.0;
    const OccupancyGrid3D& cells = field_->grid();
    stats.gridSeconds = gridCached ? 0.0 : field_->gridSeconds();
    if (stopRequested(request, stats))
    {
        finishStats(stats, roots.size(), begin);
        stats_ = stats;
        return roots;
    }

    // Backward BFS and forward rollout.
    const auto bfsBegin = std::chrono::steady_clock::now();
    std::vector<double> startPositions(model_->variableCount());
    mapping_.toFull(space, request.start, startPositions.data());
    const Eigen::Vector3d startPosition = ik_.controlledPose(startPositions.data()).translation();
    // The heuristic may have run the BFS from this goal already (the same query): then it is reused.
    if (!field_->prepareFor(goalPosition_, [&] { return stopRequested(request, stats); }))
    {
        stats.bfsSeconds = secondsSince(bfsBegin);
        finishStats(stats, roots.size(), begin);
        stats_ = stats;
        return roots;
    }
    const WorkspaceAttractors& field = *field_->attractors();
    // With a goal state among the roots, the goal cell's attractor would only duplicate it.
    const AttractorOrder order = orderAttractors(field, cells.index(cells.clampedCellOf(startPosition)),
                                                 settings_.forwardAttractors, !roots.empty());
    stats.bfsSeconds = secondsSince(bfsBegin);
    stats.attractorsFound = order.cells.size();
    stats.forwardAttractors = order.forwardCount();

    // Attractors to configurations, each IK seeded with the previous success (the first with the start).
    const auto ikBegin = std::chrono::steady_clock::now();
    std::vector<double> seed = startPositions;
    RootCandidates candidates;
    ompl::base::ScopedState<> state(si->getStateSpace());
    // One differential IK per attractor (up to a few hundred, each about a millisecond): the termination
    // condition is checked before each; once it fires, the attractors mapped so far are the candidates.
    for (std::size_t k = 0; k < order.cells.size() && !stopRequested(request, stats); ++k)
    {
        const std::size_t cell = order.cells[k];
        AttractorRecord record{cell, cells.centre(cell), k >= order.backwardCount, false, false, false};
        positions = seed;
        record.ikSucceeded = ik_.solvePosition(record.position, positions.data()).success;
        if (!record.ikSucceeded)
            ++stats.ikFailures;
        else
        {
            mapping_.fromFull(space, positions.data(), state.get());
            si->enforceBounds(state.get());
            record.valid = si->satisfiesBounds(state.get()) && si->isValid(state.get());
            if (!record.valid)
                ++stats.invalidConfigurations;
            else
            {
                seed = positions;
                candidates.add(state, record.position, records_.size());
            }
        }
        records_.push_back(record);
    }
    stats.ikSeconds = secondsSince(ikBegin);
    stats.attractorsValid = candidates.size();

    // Within the budget as they are, else one representative per k-means cluster.
    for (std::size_t record : candidates.appendWithinBudget(roots, request.maxRoots, settings_.kMeansSeed))
        records_[record].root = true;
    finishStats(stats, roots.size(), begin);
    stats_ = stats;
    return roots;
}
