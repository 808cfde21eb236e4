#pragma once
// Workspace attractors by backward BFS (paper: Algorithm 2; appendix "Backward and Forward Attractors").
//
// The BFS runs from the goal cell over free cells, 26-connected in 3D (8 in 2D), uniform cost, so a cell's
// depth is its BFS distance in steps. Every reached cell carries an attractor. When a cell w' is first
// reached from its BFS parent w (whose attractor is a), its greedy predecessor toward a is computed over
// Pred(w'): the reached neighbours of w' with a smaller depth. If the greedy predecessor is not w, w is a
// branching point: w becomes w''s attractor and is recorded (once, in discovery order); otherwise w' inherits
// a.
//
// Tie-break (greedy predecessor and forward rollout): the smallest squared Euclidean distance in whole cells
// (exact integer arithmetic); among equals the BFS parent w if it is one of them, else the first in the fixed
// neighbour order. The neighbour order is: face neighbours, then edge neighbours, then corner neighbours,
// each group sorted by (dz, dy, dx) ascending. The BFS pushes neighbours in this order too.
//
// Forward rollout: from the start cell, repeatedly step to the neighbour one step shallower, choosing the one
// nearest the current cell's attractor (same tie-break), until the goal cell; the attractors of the visited
// cells, in order and without repeats, are the forward attractors (the goal cell is its own attractor, so it
// is always among them).
//
// Occupied start or goal cells: the goal is moved to the nearest free cell and the start to the nearest
// reached cell (smallest squared distance, then smallest cell index).

#include <ompl_mgs/roots/OccupancyGrid2D.h>
#include <ompl_mgs/roots/OccupancyGrid3D.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_mgs
{
    class WorkspaceAttractors
    {
      public:
        static constexpr int UNREACHED = -1;
        /// Cells between two questions to a stop function (a 26-connected step costs well under a
        /// microsecond).
        static constexpr std::size_t STOP_CHECK_PERIOD = 4096;

        /// 26-connected over the grid's free cells (the occupancy is copied).
        explicit WorkspaceAttractors(const OccupancyGrid3D& grid);
        /// 8-connected over the grid's free cells.
        explicit WorkspaceAttractors(const OccupancyGrid2D& grid);

        /// The backward BFS from goalCell. Throws InputError when goalCell is outside the grid or every cell
        /// is occupied. stop (may be empty) is asked every few thousand cells: once it says so the BFS gives
        /// up and returns false, leaving the field unusable (computed() false).
        /// withAttractors false: the depths only (what a distance field needs); computeAttractors() adds the
        /// attractors later, the same as computing them at once.
        bool computeBackward(std::size_t goalCell, const std::function<bool()>& stop = {},
                             bool withAttractors = true);
        /// The attractors of the last computeBackward (a pass over the reached cells in discovery order);
        /// nothing when they are there already. Throws InputError before computeBackward; false when stop
        /// ended it first (no attractors; a later call starts again).
        bool computeAttractors(const std::function<bool()>& stop = {});
        bool computed() const { return computed_; }
        bool attractorsComputed() const { return attractorsComputed_; }

        /// The cell the BFS started from (goalCell, or the nearest free cell when goalCell was occupied).
        std::size_t goalCell() const { return goal_; }
        /// BFS depth of a cell in steps, UNREACHED for occupied and unreachable cells.
        int depth(std::size_t cell) const { return depth_[cell]; }
        const std::vector<std::int32_t>& depths() const { return depth_; }
        /// The attractor of a reached cell (a cell index); the goal cell is its own attractor.
        /// The attractors' accessors and the rollout throw InputError until computeAttractors() ran.
        std::size_t attractorOf(std::size_t cell) const
        {
            requireAttractors();
            return static_cast<std::size_t>(attractor_[cell]);
        }
        /// The branching points recorded by the BFS, in discovery order (the goal cell is not among them).
        const std::vector<std::size_t>& backwardAttractors() const
        {
            requireAttractors();
            return backward_;
        }

        /// The cells visited by the forward rollout from startCell (or the nearest reached cell), ending at
        /// goalCell(). Throws InputError when startCell is outside the grid.
        std::vector<std::size_t> rollout(std::size_t startCell) const;
        /// The attractors of the cells rollout(startCell) visits, in order, without repeats.
        std::vector<std::size_t> forwardAttractors(std::size_t startCell) const;

        /// The free cell nearest to cell (itself when free). Throws InputError when every cell is occupied.
        std::size_t nearestFreeCell(std::size_t cell) const;
        /// The reached cell nearest to cell (itself when reached). Throws InputError before
        /// computeBackward().
        std::size_t nearestReachedCell(std::size_t cell) const;

        std::size_t cellCount() const { return occupied_.size(); }
        bool occupied(std::size_t cell) const { return occupied_[cell] != 0; }
        /// Integer coordinates of a cell (z = 0 on a 2D grid).
        Eigen::Vector3i coordinates(std::size_t cell) const;
        std::size_t index(const Eigen::Vector3i& c) const
        {
            return static_cast<std::size_t>(c.x()) +
                   static_cast<std::size_t>(size_.x()) *
                       (static_cast<std::size_t>(c.y()) + static_cast<std::size_t>(size_.y()) * c.z());
        }
        /// Neighbour offsets in the fixed order described above.
        const std::vector<Eigen::Vector3i>& neighbourOffsets() const { return offsets_; }
        /// The cell index change of each neighbour offset, in the same order.
        const std::vector<std::ptrdiff_t>& linearNeighbourOffsets() const { return linearOffsets_; }
        bool inside(const Eigen::Vector3i& c) const
        {
            // Negative values wrap to large unsigned ones: one comparison per axis.
            return static_cast<unsigned>(c.x()) < static_cast<unsigned>(size_.x()) &&
                   static_cast<unsigned>(c.y()) < static_cast<unsigned>(size_.y()) &&
                   static_cast<unsigned>(c.z()) < static_cast<unsigned>(size_.z());
        }
        /// Away from the grid's faces every neighbour of c is inside: no bounds test is needed (never on a
        /// 2D grid, whose single layer is a face).
        bool interior(const Eigen::Vector3i& c) const
        {
            return (c.array() > 0).all() && (c.array() < size_.array() - 1).all();
        }

      private:
        void initialise(const Eigen::Vector3i& size, const std::vector<std::uint8_t>& occupancy, bool planar);
        /// The neighbour of `cell` with depth `wantedDepth` nearest to `target`, preferring `preferred` on
        /// ties; returns cellCount() when there is none.
        std::size_t greedyNeighbour(std::size_t cell, int wantedDepth, std::size_t target,
                                    std::size_t preferred) const;
        /// Same with the coordinates of cell and target already known (the BFS's inner loop).
        std::size_t greedyNeighbour(std::size_t cell, const Eigen::Vector3i& cellCoordinates, int wantedDepth,
                                    const Eigen::Vector3i& targetCoordinates, std::size_t preferred) const;
        std::size_t nearestCell(std::size_t cell, bool wantReached) const;
        void requireAttractors() const;
        /// Whether a neighbour of cell with depth <= maxDepth is strictly nearer to t than bound (squared).
        bool hasNearerPredecessor(std::size_t cell, const Eigen::Vector3i& c, int maxDepth,
                                  const Eigen::Vector3i& t, std::int64_t bound) const;

        Eigen::Vector3i size_;
        std::vector<std::uint8_t> occupied_;
        std::vector<Eigen::Vector3i> offsets_;
        std::vector<std::ptrdiff_t> linearOffsets_;  ///< index change of each offset
        std::vector<std::int32_t> depth_;
        std::vector<std::int32_t> parent_;  ///< BFS parent of each reached cell (the cell that found it)
        std::vector<std::int32_t> attractor_;
        std::vector<std::int32_t> order_;  ///< reached cells in discovery order
        std::vector<std::size_t> backward_;
        std::size_t goal_{0};
        bool computed_{false};
        bool attractorsComputed_{false};
    };
}  // namespace ompl_mgs
