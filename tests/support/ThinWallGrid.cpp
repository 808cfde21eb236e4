#include "support/ThinWallGrid.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/PortableRandom.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>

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
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, -0.5);
            bounds.setHigh(0, grid.nx() - 0.5);
            bounds.setLow(1, -0.5);
            bounds.setHigh(1, grid.ny() - 0.5);
            space->setBounds(bounds);
            problem.si = std::make_shared<ob::SpaceInformation>(space);
            problem.si->setStateValidityChecker([](const ob::State*) { return true; });
            problem.validator = std::make_shared<ThinWallMotionValidator>(problem.si.get(), grid);
            problem.si->setMotionValidator(problem.validator);
            problem.si->setup();
            problem.pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
            ob::State* s = cellState(problem.si, start);
            ob::State* g = cellState(problem.si, goal);
            problem.pdef->addStartState(s);
            problem.pdef->setGoalState(g, 1e-9);
            problem.si->freeState(s);
            problem.si->freeState(g);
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
    }  // namespace test
}  // namespace ompl_mgs
