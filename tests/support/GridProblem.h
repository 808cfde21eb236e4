#pragma once
// Shared test support: 2D and 3D occupancy grids as OMPL problems, their primitive sets and an exact
// Dijkstra. Cells have unit size; the state of cell (x, y, z) is the point (x, y, z), so the bounds of axis i
// are
// [-0.5, size_i - 0.5]. A state is valid when the cell it rounds to is inside the grid and free.
// ASCII maps: one string per row, y = row index (first row y = 0), x = column; '#' blocked, '.' free,
// 'S' start, 'G' goal (both free). 3D ASCII maps stack 2D layers (z = layer index).

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    namespace test
    {
        /// The "end effector" of a grid state is the point itself (z = 0).
        struct GridPointProvider : TaskSpaceProvider
        {
            void endEffectorPosition(const ompl::base::State* s, double xyz[3]) const override
            {
                const double* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                xyz[0] = v[0];
                xyz[1] = v[1];
                xyz[2] = 0.0;
            }
        };

        struct Cell
        {
            int x = 0;
            int y = 0;
            int z = 0;
            bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
        };

        class OccupancyGrid
        {
          public:
            /// A free grid; dims is 2 (nz must be 1) or 3.
            OccupancyGrid(int dims, int nx, int ny, int nz = 1);

            /// Parses a 2D map (see the header comment); start and goal receive the 'S' / 'G' cells if
            /// present.
            static OccupancyGrid fromAscii(const std::vector<std::string>& rows, Cell* start = nullptr,
                                           Cell* goal = nullptr);
            /// Parses a 3D map given as layers of 2D rows (layer z = index in layers).
            static OccupancyGrid fromAscii3D(const std::vector<std::vector<std::string>>& layers,
                                             Cell* start = nullptr, Cell* goal = nullptr);
            /// Each cell blocked with probability density, drawn from a seeded mt19937 (same seed, same
            /// grid).
            static OccupancyGrid random(int dims, int nx, int ny, int nz, double density, std::uint32_t seed);

            int dims() const { return dims_; }
            int size(int axis) const { return size_[axis]; }
            bool inside(const Cell& c) const;
            /// Inside and not blocked.
            bool isFree(const Cell& c) const;
            void setBlocked(const Cell& c, bool blocked);
            std::size_t cellCount() const { return blocked_.size(); }
            std::size_t index(const Cell& c) const;

          private:
            int dims_;
            std::array<int, 3> size_;
            std::vector<std::uint8_t> blocked_;
        };

        enum class GridConnectivity
        {
            Four,      // 2D axis moves
            Eight,     // 2D axis and diagonal moves
            Six,       // 3D axis moves
            TwentySix  // 3D axis, face- and space-diagonal moves
        };

        /// The moves of a connectivity as lattice primitives (resolution 1 per axis), in a fixed order.
        /// lengthCosts: costs 1 / sqrt(2) / sqrt(3) by the move's length; otherwise every cost is 1.
        std::vector<MotionPrimitive> gridPrimitives(GridConnectivity connectivity, bool lengthCosts);

        /// Valid when the state rounds to a free cell; counts its calls (the planners' checks are counted by
        /// them).
        class GridValidityChecker : public ompl::base::StateValidityChecker
        {
          public:
            GridValidityChecker(const ompl::base::SpaceInformationPtr& si, const OccupancyGrid& grid);
            bool isValid(const ompl::base::State* state) const override;
            std::size_t calls() const { return calls_.load(); }

          private:
            const OccupancyGrid grid_;
            mutable std::atomic<std::size_t> calls_{0};
        };

        struct GridProblem
        {
            OccupancyGrid grid{2, 1, 1};
            Cell start;
            Cell goal;
            ompl::base::SpaceInformationPtr si;
            ompl::base::ProblemDefinitionPtr pdef;
            std::shared_ptr<GridValidityChecker> checker;
        };

        /// An OMPL problem over RealVectorStateSpace(grid.dims()) from start to the exact goal state
        /// (GoalState). Motions are checked every checkStepCells cells (0.1 by default).
        GridProblem makeGridProblem(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
                                    double checkStepCells = 0.1);

        /// The state of a cell, in a state allocated by si (caller frees it).
        ompl::base::State* cellState(const ompl::base::SpaceInformationPtr& si, const Cell& cell);

        /// Lowers OMPL's console output to warnings (planners inform on every solve).
        void quietOmplLogs();

        /// Exact optimal cost from start to goal over the given primitives (both end cells free), or none.
        std::optional<double> gridDijkstra(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
                                           const std::vector<MotionPrimitive>& primitives);
    }  // namespace test
}  // namespace ompl_mgs
