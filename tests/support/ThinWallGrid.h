#pragma once
// Test support for lazy edge evaluation: 2D grids whose lattice points are all valid states but whose
// motions are blocked by thin walls (segments between cells). A motion is invalid exactly when its straight
// segment touches a wall (closed segments), so an eager planner rejects the edge at generation and a lazy
// one only when it checks it. Walls lie on half-integer lines; every coordinate involved is exact in
// floating point, so the planners' checks and thinWallDijkstra agree bit for bit.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "support/GridProblem.h"

namespace ompl_mgs
{
    namespace test
    {
        struct ThinWall
        {
            double x0, y0, x1, y1;
        };

        class ThinWallGrid
        {
          public:
            ThinWallGrid(int nx, int ny, std::vector<ThinWall> walls);
            /// count unit walls on random half-integer lines between cells (seeded, portable).
            static ThinWallGrid random(int nx, int ny, int count, std::uint32_t seed);

            int nx() const { return nx_; }
            int ny() const { return ny_; }
            const std::vector<ThinWall>& walls() const { return walls_; }
            bool inside(const Cell& c) const { return c.x >= 0 && c.y >= 0 && c.x < nx_ && c.y < ny_; }
            /// True when the closed segment a-b touches no wall.
            bool segmentFree(double ax, double ay, double bx, double by) const;

          private:
            int nx_;
            int ny_;
            std::vector<ThinWall> walls_;
        };

        /// OMPL motion validator for a ThinWallGrid (every state in bounds is valid); counts its calls.
        class ThinWallMotionValidator : public ompl::base::MotionValidator
        {
          public:
            ThinWallMotionValidator(ompl::base::SpaceInformation* si, const ThinWallGrid& grid);
            bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
            bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                             std::pair<ompl::base::State*, double>& lastValid) const override;
            std::size_t calls() const { return calls_.load(); }

          private:
            const ThinWallGrid grid_;
            mutable std::atomic<std::size_t> calls_{0};
        };

        struct ThinWallProblem
        {
            ThinWallGrid grid{1, 1, {}};
            Cell start;
            Cell goal;
            ompl::base::SpaceInformationPtr si;
            ompl::base::ProblemDefinitionPtr pdef;
            std::shared_ptr<ThinWallMotionValidator> validator;
        };

        /// RealVectorStateSpace(2) over [-0.5, n - 0.5], all states valid, motions by the walls, GoalState.
        ThinWallProblem makeThinWallProblem(const ThinWallGrid& grid, const Cell& start, const Cell& goal);

        /// Exact optimal cost over the primitives (2D deltas) with the walls' edge validity, or none.
        std::optional<double> thinWallDijkstra(const ThinWallGrid& grid, const Cell& start, const Cell& goal,
                                               const std::vector<MotionPrimitive>& primitives);

        /// A thin-wall query and its thinWallDijkstra optimum over the moves it was made with (none:
        /// unsolvable). The planners' lazy-edge tests share these.
        struct ThinWallCase
        {
            ThinWallGrid grid{1, 1, {}};
            Cell start;
            Cell goal;
            std::optional<double> optimum;
        };

        /// 7 x 5 points, a wall between columns 2 and 3 from y = -0.5 to 3.5, from (0, 0) to (5, 0): the only
        /// way round is at y = 4. Requires the optimum to exist and to exceed the free-space optimum of 5.
        ThinWallCase detourCase(const std::vector<MotionPrimitive>& moves);
        /// 24 x 24 points, 520 random unit walls (ThinWallGrid::random), from (1, 2) to (21, 20); the
        /// seed decides whether it is solvable.
        ThinWallCase randomWallsCase(std::uint32_t seed, const std::vector<MotionPrimitive>& moves);
        /// 9 x 9 points, the goal (4, 4) closed in by four walls, from (0, 0). Every lattice point stays a
        /// valid state; requires the query to be unsolvable.
        ThinWallCase boxedGoalCase(const std::vector<MotionPrimitive>& moves);
        /// 40 x 40 points, no walls, from (2, 3) to (35, 30).
        ThinWallCase openCase(const std::vector<MotionPrimitive>& moves);

        /// The states (as values) of the solution path of problem. Requires the path to start and end exactly
        /// at problem.start and problem.goal and every edge to touch no wall.
        std::vector<std::vector<double>> checkedSolutionStates(const ThinWallProblem& problem);
    }  // namespace test
}  // namespace ompl_mgs
