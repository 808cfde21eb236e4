#pragma once
// The BFS depths of Algorithm 2 as a workspace distance to the goal (metres = depth * voxel size), defined
// everywhere: cells the BFS did not reach (occupied, inflated or sealed off) get the depth of the nearest
// reached cell plus the steps to it, ignoring occupancy; points outside the grid add their distance to the
// nearest grid cell. Immutable once built, so it can be shared by several heuristics and threads.

#include <ompl_mgs/roots/OccupancyGrid3D.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_mgs
{
    class WorkspaceDistanceField
    {
      public:
        /// attractors must have run computeBackward() on a field of this grid. stop (may be empty) is asked
        /// now and then; once it says so the filling gives up and complete() is false (the field is
        /// unusable).
        WorkspaceDistanceField(const OccupancyGrid3D& grid, const WorkspaceAttractors& attractors,
                               const std::function<bool()>& stop = {});
        bool complete() const { return complete_; }

        /// Distance from p to the goal through free workspace, in metres (nearest cell, no interpolation).
        /// No allocation.
        double distance(const Eigen::Vector3d& p) const;
        /// The filled depth of a cell in steps.
        std::int32_t steps(std::size_t cell) const { return steps_[cell]; }

      private:
        Eigen::Vector3d lower_;
        double resolution_;
        Eigen::Vector3i size_;
        std::vector<std::int32_t> steps_;
        bool complete_{false};
    };
}  // namespace ompl_mgs
