#include "support/GridProblem.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>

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
        OccupancyGrid::OccupancyGrid(int dims, int nx, int ny, int nz) : dims_(dims), size_{nx, ny, nz}
        {
            if (dims != 2 && dims != 3)
                throw InputError("OccupancyGrid: dims", "must be 2 or 3, got " + std::to_string(dims));
            if (nx < 1 || ny < 1 || nz < 1 || (dims == 2 && nz != 1))
                throw InputError("OccupancyGrid: size", "every axis needs at least one cell (nz = 1 in 2D)");
            blocked_.assign(static_cast<std::size_t>(nx) * ny * nz, 0);
        }

        OccupancyGrid OccupancyGrid::fromAscii(const std::vector<std::string>& rows, Cell* start, Cell* goal)
        {
            return fromAscii3D({rows}, start, goal);
        }

        OccupancyGrid OccupancyGrid::fromAscii3D(const std::vector<std::vector<std::string>>& layers,
                                                 Cell* start, Cell* goal)
        {
            if (layers.empty() || layers[0].empty() || layers[0][0].empty())
                throw InputError("OccupancyGrid::fromAscii", "empty map");
            const int nz = static_cast<int>(layers.size());
            const int ny = static_cast<int>(layers[0].size());
            const int nx = static_cast<int>(layers[0][0].size());
            OccupancyGrid grid(nz == 1 ? 2 : 3, nx, ny, nz);
            for (int z = 0; z < nz; ++z)
            {
                if (static_cast<int>(layers[z].size()) != ny)
                    throw InputError("OccupancyGrid::fromAscii: layer " + std::to_string(z),
                                     "row count differs");
                for (int y = 0; y < ny; ++y)
                {
                    const std::string& row = layers[z][y];
                    if (static_cast<int>(row.size()) != nx)
                        throw InputError("OccupancyGrid::fromAscii: row " + std::to_string(y),
                                         "length differs from the first row");
                    for (int x = 0; x < nx; ++x)
                    {
                        const char c = row[x];
                        const Cell cell{x, y, z};
                        if (c == '#')
                            grid.setBlocked(cell, true);
                        else if (c == 'S' && start != nullptr)
                            *start = cell;
                        else if (c == 'G' && goal != nullptr)
                            *goal = cell;
                        else if (c != '.' && c != 'S' && c != 'G')
                            throw InputError("OccupancyGrid::fromAscii: row " + std::to_string(y),
                                             std::string("unknown character '") + c + "'");
                    }
                }
            }
            return grid;
        }

        OccupancyGrid OccupancyGrid::random(int dims, int nx, int ny, int nz, double density,
                                            std::uint32_t seed)
        {
            OccupancyGrid grid(dims, nx, ny, nz);
            std::mt19937 rng(seed);
            // 24 random bits to a double: the same on every standard library (distributions are not).
            for (auto& b : grid.blocked_)
                b = (static_cast<double>(rng() >> 8) * (1.0 / 16777216.0)) < density ? 1 : 0;
            return grid;
        }

        bool OccupancyGrid::inside(const Cell& c) const
        {
            return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < size_[0] && c.y < size_[1] && c.z < size_[2];
        }

        std::size_t OccupancyGrid::index(const Cell& c) const
        {
            return static_cast<std::size_t>(c.x) +
                   static_cast<std::size_t>(size_[0]) *
                       (static_cast<std::size_t>(c.y) + static_cast<std::size_t>(size_[1]) * c.z);
        }

        bool OccupancyGrid::isFree(const Cell& c) const
        {
            return inside(c) && blocked_[index(c)] == 0;
        }

        void OccupancyGrid::setBlocked(const Cell& c, bool blocked)
        {
            if (!inside(c))
                throw InputError("OccupancyGrid::setBlocked", "cell outside the grid");
            blocked_[index(c)] = blocked ? 1 : 0;
        }

        std::vector<MotionPrimitive> gridPrimitives(GridConnectivity connectivity, bool lengthCosts)
        {
            const bool is3d =
                connectivity == GridConnectivity::Six || connectivity == GridConnectivity::TwentySix;
            const bool diagonals =
                connectivity == GridConnectivity::Eight || connectivity == GridConnectivity::TwentySix;
            const int dims = is3d ? 3 : 2;
            std::vector<MotionPrimitive> result;
            const int zRange = is3d ? 1 : 0;
            for (int dz = -zRange; dz <= zRange; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                    {
                        const int nonZero = (dx != 0) + (dy != 0) + (dz != 0);
                        if (nonZero == 0 || (!diagonals && nonZero > 1))
                            continue;
                        MotionPrimitive p;
                        p.delta = dims == 2 ? std::vector<int>{dx, dy} : std::vector<int>{dx, dy, dz};
                        p.cost = lengthCosts ? std::sqrt(static_cast<double>(nonZero)) : 1.0;
                        result.push_back(p);
                    }
            return result;
        }

        GridValidityChecker::GridValidityChecker(const ob::SpaceInformationPtr& si, const OccupancyGrid& grid)
            : ob::StateValidityChecker(si), grid_(grid)
        {
        }

        bool GridValidityChecker::isValid(const ob::State* state) const
        {
            calls_.fetch_add(1, std::memory_order_relaxed);
            const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
            Cell c;
            int* coords[3] = {&c.x, &c.y, &c.z};
            for (int i = 0; i < grid_.dims(); ++i)
            {
                const double rounded = std::floor(values[i] + 0.5);
                if (!(rounded >= -1.0 && rounded <= grid_.size(i)))
                    return false;
                *coords[i] = static_cast<int>(rounded);
            }
            return grid_.isFree(c);
        }

        GridProblem makeGridProblem(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
                                    double checkStepCells)
        {
            GridProblem problem;
            problem.grid = grid;
            problem.start = start;
            problem.goal = goal;
            std::vector<int> sizes;
            for (int i = 0; i < grid.dims(); ++i)
                sizes.push_back(grid.size(i));
            const auto space = cellSpace(sizes);
            problem.si = std::make_shared<ob::SpaceInformation>(space);
            problem.checker = std::make_shared<GridValidityChecker>(problem.si, grid);
            problem.si->setStateValidityChecker(problem.checker);
            problem.si->setStateValidityCheckingResolution(checkStepCells / space->getMaximumExtent());
            problem.si->setup();
            problem.pdef = cellProblemDefinition(problem.si, start, goal);
            return problem;
        }

        ob::State* cellState(const ob::SpaceInformationPtr& si, const Cell& cell)
        {
            ob::State* state = si->allocState();
            auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
            const int c[3] = {cell.x, cell.y, cell.z};
            for (unsigned int i = 0; i < si->getStateDimension(); ++i)
                values[i] = c[i];
            return state;
        }

        void quietOmplLogs()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }

        std::optional<double> gridDijkstra(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
                                           const std::vector<MotionPrimitive>& primitives)
        {
            if (!grid.isFree(start) || !grid.isFree(goal))
                return std::nullopt;
            std::vector<double> dist(grid.cellCount(), std::numeric_limits<double>::infinity());
            using Item = std::pair<double, std::size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
            const auto cellOf = [&grid](std::size_t index)
            {
                Cell c;
                c.x = static_cast<int>(index % grid.size(0));
                c.y = static_cast<int>((index / grid.size(0)) % grid.size(1));
                c.z = static_cast<int>(index / (static_cast<std::size_t>(grid.size(0)) * grid.size(1)));
                return c;
            };
            dist[grid.index(start)] = 0.0;
            queue.push({0.0, grid.index(start)});
            const std::size_t target = grid.index(goal);
            while (!queue.empty())
            {
                const auto [d, index] = queue.top();
                queue.pop();
                if (d > dist[index])
                    continue;
                if (index == target)
                    return d;
                const Cell c = cellOf(index);
                for (const auto& p : primitives)
                {
                    Cell n = c;
                    n.x += p.delta[0];
                    n.y += p.delta[1];
                    if (p.delta.size() > 2)
                        n.z += p.delta[2];
                    if (!grid.isFree(n))
                        continue;
                    const double nd = d + p.cost;
                    const std::size_t ni = grid.index(n);
                    if (nd < dist[ni])
                    {
                        dist[ni] = nd;
                        queue.push({nd, ni});
                    }
                }
            }
            return std::nullopt;
        }
    }  // namespace test
}  // namespace ompl_mgs
