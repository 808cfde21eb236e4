#pragma once
// Private to the roots module: the steps of Algorithm 2 that the workspace (3D) and planar (x-y) root
// selectors share once they have a grid and a backward BFS: which attractors to try and in what order, and
// the budget cut of the valid candidates. How an attractor becomes a configuration (IK in 3D, setting x, y
// and theta in 2D) and how the grid is bounded differ, and stay in each selector.

#include <ompl/base/ScopedState.h>
#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/RootSelector.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    double secondsSince(std::chrono::steady_clock::time_point begin);

    /// @throws InputError("<selector>: obstacle i", ...) for an obstacle without geometry
    void requireObstacleGeometry(const std::vector<WorkspaceObstacle>& obstacles, const char* selector);

    /// Algorithm 2, line 1: checks the request and starts the roots with its valid goal states (counted in
    /// stats.goalRoots). @throws InputError(selector, ...) when the request has no si or start
    std::vector<ompl::base::ScopedState<>> startWithGoalRoots(const RootRequest& request,
                                                              const char* selector,
                                                              RootSelectionStats& stats);

    /// The attractors to try, in order: the backward ones first, then the forward ones not among them.
    struct AttractorOrder
    {
        std::vector<std::size_t> cells;
        /// cells[k] was collected by the forward rollout exactly when k >= backwardCount.
        std::size_t backwardCount{0};

        std::size_t forwardCount() const { return cells.size() - std::min(cells.size(), backwardCount); }
    };

    /// The attractors of field (after computeBackward) for a query starting in startCell. dropGoalCell
    /// removes the goal cell's own attractor, which would only repeat a goal state already among the roots.
    AttractorOrder orderAttractors(const WorkspaceAttractors& field, std::size_t startCell, bool withForward,
                                   bool dropGoalCell);

    /// The valid configurations found for attractors, with the workspace point each stands for and the index
    /// of its attractor record; cut to the root budget at the end (Algorithm 2, "Cluster").
    class RootCandidates
    {
      public:
        void add(const ompl::base::ScopedState<>& state, const Eigen::Vector3d& position, std::size_t record);
        std::size_t size() const { return states_.size(); }

        /// Appends to roots the candidates that fit in what maxRoots leaves: all of them, or else the
        /// representative of each k-means cluster (seeded with seed). Returns the record of each one
        /// appended.
        std::vector<std::size_t> appendWithinBudget(std::vector<ompl::base::ScopedState<>>& roots,
                                                    std::size_t maxRoots, std::uint32_t seed) const;

      private:
        std::vector<ompl::base::ScopedState<>> states_;
        std::vector<Eigen::Vector3d> positions_;
        std::vector<std::size_t> records_;
    };

    /// Whether request's termination condition (if any) has fired; sets stats.stopped when it has.
    bool stopRequested(const RootRequest& request, RootSelectionStats& stats);

    /// Records how a selection ended (roots returned, total time) in stats.
    void finishStats(RootSelectionStats& stats, std::size_t rootCount,
                     std::chrono::steady_clock::time_point begin);
}  // namespace ompl_mgs
