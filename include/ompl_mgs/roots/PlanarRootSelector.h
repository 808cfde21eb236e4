#pragma once
// Workspace-aware roots for x-y-theta navigation (paper appendix "Generalization"): Algorithm 2 on a 2D
// occupancy grid (obstacles within a height band projected onto x-y, 8-connected BFS from the goal's x-y),
// attractors mapped to configurations directly: the start state with x and y set to the attractor's cell
// centre and theta taken from the start for attractors nearer the start (x-y distance, ties to the start) and
// from the goal for those nearer the goal. Invalid configurations are dropped; k-means cuts to the budget.
// The goal must be given as states (the first one is the BFS root).

#include <ompl_mgs/roots/ObstacleVoxelizer.h>
#include <ompl_mgs/roots/RootSelector.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace ompl_mgs
{
    struct PlanarRootSettings
    {
        double cellSize{MOBILE_VOXEL_SIZE};
        double inflation{DEFAULT_INFLATION};
        double zMin{0.0};  ///< height band of the obstacles that matter (the robot's height)
        double zMax{2.0};
        /// Grid bounds; empty = the x-y box of the start, the goal and every obstacle, padded by `padding`.
        std::optional<Eigen::AlignedBox2d> bounds;
        double padding{1.0};
        /// Where x, y and theta are in the space's copyToReals() order (SE2: 0, 1, 2).
        unsigned int xIndex{0}, yIndex{1}, thetaIndex{2};
        std::uint32_t kMeansSeed{1};
        bool forwardAttractors{true};
    };

    class PlanarRootSelector : public RootSelector
    {
      public:
        /// One x-y attractor of the last selection and what became of it.
        struct Record
        {
            std::size_t cell;
            Eigen::Vector2d position;
            bool thetaFromStart;
            bool valid;
            bool root;
        };

        /// Throws InputError for bad settings or a null obstacle geometry.
        explicit PlanarRootSelector(std::vector<WorkspaceObstacle> obstacles,
                                    PlanarRootSettings settings = PlanarRootSettings());

        std::string name() const override { return "planar"; }
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;

        /// The grid of the last selection (built on the first call with fixed bounds, else for each query).
        const OccupancyGrid2D* grid() const { return grid_.get(); }
        const std::vector<Record>& attractors() const { return records_; }

      private:
        void buildGrid(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

        std::vector<WorkspaceObstacle> obstacles_;
        PlanarRootSettings settings_;
        std::unique_ptr<OccupancyGrid2D> grid_;
        Eigen::AlignedBox2d gridBox_;
        std::vector<Record> records_;
    };
}  // namespace ompl_mgs
