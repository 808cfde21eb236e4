#include "support/ThinWallGrid.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/PortableRandom.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>

#include "support/CellProblem.h"

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace test
    {
        namespace
        {
            int orientation(double ax, double ay, double bx, double by, double cx, double cy)
            {
                const double v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
                return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
            }

            bool onSegment(double ax, double ay, double bx, double by, double cx, double cy)
            {
                // c collinear with a-b: inside its bounding box.
                return std::min(ax, bx) <= cx && cx <= std::max(ax, bx) && std::min(ay, by) <= cy &&
                       cy <= std::max(ay, by);
            }

            bool intersects(double ax, double ay, double bx, double by, const ThinWall& w)
            {
                const int o1 = orientation(ax, ay, bx, by, w.x0, w.y0);
                const int o2 = orientation(ax, ay, bx, by, w.x1, w.y1);
                const int o3 = orientation(w.x0, w.y0, w.x1, w.y1, ax, ay);
                const int o4 = orientation(w.x0, w.y0, w.x1, w.y1, bx, by);
                if (o1 != o2 && o3 != o4)
                    return true;
                return (o1 == 0 && onSegment(ax, ay, bx, by, w.x0, w.y0)) ||
                       (o2 == 0 && onSegment(ax, ay, bx, by, w.x1, w.y1)) ||
                       (o3 == 0 && onSegment(w.x0, w.y0, w.x1, w.y1, ax, ay)) ||
                       (o4 == 0 && onSegment(w.x0, w.y0, w.x1, w.y1, bx, by));
            }

            const double* valuesOf(const ob::State* s)
            {
                return s->as<ob::RealVectorStateSpace::StateType>()->values;
            }

            // A case with its exact answer over moves.
            ThinWallCase makeCase(ThinWallGrid grid, const Cell& start, const Cell& goal,
                                  const std::vector<MotionPrimitive>& moves)
            {
                ThinWallCase c;
                c.grid = std::move(grid);
                c.start = start;
                c.goal = goal;
                c.optimum = thinWallDijkstra(c.grid, start, goal, moves);
                return c;
            }
        }  // namespace

        ThinWallGrid::ThinWallGrid(int nx, int ny, std::vector<ThinWall> walls)
            : nx_(nx), ny_(ny), walls_(std::move(walls))
        {
        }

        ThinWallGrid ThinWallGrid::random(int nx, int ny, int count, std::uint32_t seed)
        {
            std::mt19937 rng(seed);
            std::vector<ThinWall> walls;
            for (int i = 0; i < count; ++i)
            {
                // Draws in sequenced statements (argument evaluation order is unspecified).
                const double u = uniformUnit(rng);
                const double a = uniformUnit(rng);
                const double b = uniformUnit(rng);
                if (u < 0.5)
                {
                    // Vertical wall between columns k and k+1, one cell long.
                    const double x = std::floor(a * (nx - 1)) + 0.5;
                    const double y = std::floor(b * ny) - 0.5;
                    walls.push_back(ThinWall{x, y, x, y + 1.0});
                }
                else
                {
                    const double y = std::floor(a * (ny - 1)) + 0.5;
                    const double x = std::floor(b * nx) - 0.5;
                    walls.push_back(ThinWall{x, y, x + 1.0, y});
                }
            }
            return ThinWallGrid(nx, ny, std::move(walls));
        }

        bool ThinWallGrid::segmentFree(double ax, double ay, double bx, double by) const
        {
            for (const ThinWall& w : walls_)
                if (intersects(ax, ay, bx, by, w))
                    return false;
            return true;
        }

        ThinWallMotionValidator::ThinWallMotionValidator(ob::SpaceInformation* si, const ThinWallGrid& grid)
            : ob::MotionValidator(si), grid_(grid)
        {
        }

        bool ThinWallMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const
        {
            ++calls_;
            const double* a = valuesOf(s1);
            const double* b = valuesOf(s2);
            const bool free = si_->satisfiesBounds(s2) && grid_.segmentFree(a[0], a[1], b[0], b[1]);
            if (free)
                ++valid_;
            else
                ++invalid_;
            return free;
        }

        bool ThinWallMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                                  std::pair<ob::State*, double>& lastValid) const
        {
            const bool free = checkMotion(s1, s2);
            if (!free)
            {
                // No interpolation needed by the tests: report the start as the last valid state.
                if (lastValid.first != nullptr)
                    si_->copyState(lastValid.first, s1);
                lastValid.second = 0.0;
            }
            return free;
        }

        ThinWallProblem makeThinWallProblem(const ThinWallGrid& grid, const Cell& start, const Cell& goal)
        {
            ThinWallProblem problem;
            problem.grid = grid;
            problem.start = start;
            problem.goal = goal;
            problem.si = std::make_shared<ob::SpaceInformation>(cellSpace({grid.nx(), grid.ny()}));
            problem.si->setStateValidityChecker([](const ob::State*) { return true; });
            problem.validator = std::make_shared<ThinWallMotionValidator>(problem.si.get(), grid);
            problem.si->setMotionValidator(problem.validator);
            problem.si->setup();
            problem.pdef = cellProblemDefinition(problem.si, start, goal);
            return problem;
        }

        std::optional<double> thinWallDijkstra(const ThinWallGrid& grid, const Cell& start, const Cell& goal,
                                               const std::vector<MotionPrimitive>& primitives)
        {
            if (!grid.inside(start) || !grid.inside(goal))
                return std::nullopt;
            const auto index = [&grid](const Cell& c)
            {
                return std::size_t(c.y) * grid.nx() + c.x;
            };
            std::vector<double> dist(std::size_t(grid.nx()) * grid.ny(),
                                     std::numeric_limits<double>::infinity());
            using Item = std::pair<double, std::size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
            dist[index(start)] = 0.0;
            queue.push({0.0, index(start)});
            while (!queue.empty())
            {
                const auto [d, i] = queue.top();
                queue.pop();
                if (d > dist[i])
                    continue;
                const Cell c{int(i % grid.nx()), int(i / grid.nx()), 0};
                if (c == goal)
                    return d;
                for (const auto& p : primitives)
                {
                    const Cell n{c.x + p.delta[0], c.y + p.delta[1], 0};
                    if (!grid.inside(n) || !grid.segmentFree(c.x, c.y, n.x, n.y))
                        continue;
                    const double nd = d + p.cost;
                    if (nd < dist[index(n)])
                    {
                        dist[index(n)] = nd;
                        queue.push({nd, index(n)});
                    }
                }
            }
            return std::nullopt;
        }

        ThinWallCase detourCase(const std::vector<MotionPrimitive>& moves)
        {
            const ThinWallGrid grid(7, 5, {ThinWall{2.5, -0.5, 2.5, 3.5}});
            ThinWallCase c = makeCase(grid, {0, 0, 0}, {5, 0, 0}, moves);
            REQUIRE(c.optimum);
            CHECK(*c.optimum > 5.0 + 1e-9);
            return c;
        }

        ThinWallCase randomWallsCase(std::uint32_t seed, const std::vector<MotionPrimitive>& moves)
        {
            return makeCase(ThinWallGrid::random(24, 24, 520, seed), {1, 2, 0}, {21, 20, 0}, moves);
        }

        ThinWallCase boxedGoalCase(const std::vector<MotionPrimitive>& moves)
        {
            const ThinWallGrid grid(9, 9,
                                    {ThinWall{3.5, 3.5, 4.5, 3.5}, ThinWall{4.5, 3.5, 4.5, 4.5},
                                     ThinWall{4.5, 4.5, 3.5, 4.5}, ThinWall{3.5, 4.5, 3.5, 3.5}});
            ThinWallCase c = makeCase(grid, {0, 0, 0}, {4, 4, 0}, moves);
            REQUIRE_FALSE(c.optimum);
            return c;
        }

        ThinWallCase openCase(const std::vector<MotionPrimitive>& moves)
        {
            return makeCase(ThinWallGrid(40, 40, {}), {2, 3, 0}, {35, 30, 0}, moves);
        }

        std::vector<std::vector<double>> checkedSolutionStates(const ThinWallProblem& problem)
        {
            const auto* path = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            std::vector<std::vector<double>> states;
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                std::vector<double> v;
                problem.si->getStateSpace()->copyToReals(v, path->getState(i));
                states.push_back(std::move(v));
            }
            REQUIRE(states.front() == std::vector<double>{double(problem.start.x), double(problem.start.y)});
            REQUIRE(states.back() == std::vector<double>{double(problem.goal.x), double(problem.goal.y)});
            for (std::size_t i = 1; i < states.size(); ++i)
            {
                const auto& a = states[i - 1];
                const auto& b = states[i];
                REQUIRE(problem.grid.segmentFree(a[0], a[1], b[0], b[1]));
            }
            return states;
        }
    }  // namespace test
}  // namespace ompl_mgs
