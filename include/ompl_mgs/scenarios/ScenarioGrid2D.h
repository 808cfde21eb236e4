#pragma once
// The 2D grid domain: occupancy maps with queries, as small text files (format "grid2d 1",
// docs/scenarios.md):
//
//   # comment lines start with '#'
//   grid2d 1
//   size WIDTH HEIGHT
//   query START_X START_Y GOAL_X GOAL_Y      (one line per query, cells as integers)
//   map
//   HEIGHT rows of WIDTH characters: '.' free, '#' blocked; the first row is y = 0, column = x
//
// Every generated query joins two free cells of one 4-connected component, so it has a solution.

#include <ompl_mgs/scenarios/ScenarioRandom.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct GridQuery
    {
        int startX{0}, startY{0}, goalX{0}, goalY{0};
        bool operator==(const GridQuery& o) const
        {
            return startX == o.startX && startY == o.startY && goalX == o.goalX && goalY == o.goalY;
        }
    };

    struct GridMap
    {
        int width{0};
        int height{0};
        std::vector<std::uint8_t> blocked;  ///< width * height, index y * width + x; 1 = blocked
        std::vector<GridQuery> queries;

        bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
        /// Inside and not blocked.
        bool isFree(int x, int y) const
        {
            return inside(x, y) && blocked[static_cast<std::size_t>(y) * width + x] == 0;
        }
        bool operator==(const GridMap& o) const
        {
            return width == o.width && height == o.height && blocked == o.blocked && queries == o.queries;
        }
    };

    /// Parses map text; source names it in errors. @throws InputError("SOURCE: line N", ...)
    GridMap parseGridMap(const std::string& text, const std::string& source);
    /// @throws InputError (missing file, bad content)
    GridMap readGridMap(const std::string& path);
    /// The text parseGridMap reads back to an equal map.
    std::string gridMapToText(const GridMap& map);
    /// @throws InputError when the file cannot be written
    void writeGridMap(const GridMap& map, const std::string& path);

    /// Number of 4-connected unit steps from (x, y) to every cell (-1 when unreachable or blocked), by
    /// breadth-first search; index y * width + x.
    std::vector<int> gridStepDistances(const GridMap& map, int x, int y);

    /// A random map: a border wall, walls with doors splitting it into rooms and rectangular blocks, then
    /// queryCount queries whose start and goal are connected and at least a third of the map apart (steps).
    /// width and height at least 16. @throws InputError for smaller sizes
    GridMap generateGridMap(ScenarioRandom& random, int width, int height, int queryCount);
}  // namespace ompl_mgs
