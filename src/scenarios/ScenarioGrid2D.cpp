#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioGrid2D.h>

#include <algorithm>
#include <deque>
#include <fstream>
#include <sstream>

namespace ompl_mgs
{
    namespace
    {
        std::string lineWhere(const std::string& source, int line)
        {
            return source + ": line " + std::to_string(line);
        }

        /// Reads exactly count integers from the rest of a line.
        std::vector<int> readInts(std::istringstream& in, std::size_t count, const std::string& where)
        {
            std::vector<int> values;
            int v = 0;
            while (in >> v)
                values.push_back(v);
            if (!in.eof() || values.size() != count)
                throw InputError(where, "expected " + std::to_string(count) + " integers");
            return values;
        }

        void fillRect(GridMap& map, int x0, int y0, int x1, int y1)
        {
            for (int y = std::max(0, y0); y <= std::min(map.height - 1, y1); ++y)
                for (int x = std::max(0, x0); x <= std::min(map.width - 1, x1); ++x)
                    map.blocked[static_cast<std::size_t>(y) * map.width + x] = 1;
        }

        void clearRect(GridMap& map, int x0, int y0, int x1, int y1)
        {
            for (int y = std::max(1, y0); y <= std::min(map.height - 2, y1); ++y)
                for (int x = std::max(1, x0); x <= std::min(map.width - 2, x1); ++x)
                    map.blocked[static_cast<std::size_t>(y) * map.width + x] = 0;
        }
    }  // namespace

    GridMap parseGridMap(const std::string& text, const std::string& source)
    {
        GridMap map;
        std::istringstream in(text);
        std::string line;
        int lineNumber = 0;
        bool header = false, sized = false;
        while (std::getline(in, line))
        {
            ++lineNumber;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.empty() || line[0] == '#')
                continue;
            const std::string where = lineWhere(source, lineNumber);
            std::istringstream fields(line);
            std::string keyword;
            fields >> keyword;
            if (!header)
            {
                std::string version;
                fields >> version;
                if (keyword != "grid2d" || version != "1")
                    throw InputError(where, "expected the header 'grid2d 1'");
                header = true;
            }
            else if (keyword == "size")
            {
                const std::vector<int> v = readInts(fields, 2, where);
                if (v[0] < 1 || v[1] < 1 || v[0] > 100000 || v[1] > 100000)
                    throw InputError(where, "size must be positive");
                map.width = v[0];
                map.height = v[1];
                sized = true;
            }
            else if (keyword == "query")
            {
                const std::vector<int> v = readInts(fields, 4, where);
                map.queries.push_back({v[0], v[1], v[2], v[3]});
            }
            else if (keyword == "map")
            {
                if (!sized)
                    throw InputError(where, "'map' before 'size'");
                map.blocked.assign(static_cast<std::size_t>(map.width) * map.height, 0);
                for (int y = 0; y < map.height; ++y)
                {
                    ++lineNumber;
                    if (!std::getline(in, line))
                        throw InputError(lineWhere(source, lineNumber), "map has " + std::to_string(y) +
                                                                            " rows, size says " +
                                                                            std::to_string(map.height));
                    if (!line.empty() && line.back() == '\r')
                        line.pop_back();
                    if (static_cast<int>(line.size()) != map.width)
                        throw InputError(lineWhere(source, lineNumber),
                                         "row of " + std::to_string(line.size()) + " cells, size says " +
                                             std::to_string(map.width));
                    for (int x = 0; x < map.width; ++x)
                    {
                        if (line[x] != '.' && line[x] != '#')
                            throw InputError(
                                lineWhere(source, lineNumber),
                                std::string("cell character '") + line[x] + "' (use '.' or '#')");
                        map.blocked[static_cast<std::size_t>(y) * map.width + x] = line[x] == '#' ? 1 : 0;
                    }
                }
                for (std::size_t q = 0; q < map.queries.size(); ++q)
                {
                    const GridQuery& g = map.queries[q];
                    if (!map.isFree(g.startX, g.startY) || !map.isFree(g.goalX, g.goalY))
                        throw InputError(source + ": query " + std::to_string(q + 1),
                                         "start or goal outside the map or blocked");
                }
                return map;
            }
            else
                throw InputError(where, "unknown keyword '" + keyword + "'");
        }
        throw InputError(source, header ? "no 'map' section" : "empty file (expected 'grid2d 1')");
    }

    GridMap readGridMap(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw InputError(path, "cannot open file");
        std::ostringstream text;
        text << in.rdbuf();
        return parseGridMap(text.str(), path);
    }

    std::string gridMapToText(const GridMap& map)
    {
        std::ostringstream out;
        out << "# ompl_mgs 2D grid map (docs/scenarios.md)\n";
        out << "grid2d 1\n";
        out << "size " << map.width << ' ' << map.height << '\n';
        for (const GridQuery& q : map.queries)
            out << "query " << q.startX << ' ' << q.startY << ' ' << q.goalX << ' ' << q.goalY << '\n';
        out << "map\n";
        for (int y = 0; y < map.height; ++y)
        {
            for (int x = 0; x < map.width; ++x)
                out << (map.isFree(x, y) ? '.' : '#');
            out << '\n';
        }
        return out.str();
    }

    void writeGridMap(const GridMap& map, const std::string& path)
    {
        std::ofstream out(path, std::ios::binary);
        out << gridMapToText(map);
        if (!out)
            throw InputError(path, "cannot write file");
    }

    std::vector<int> gridStepDistances(const GridMap& map, int x, int y)
    {
        std::vector<int> distance(static_cast<std::size_t>(map.width) * map.height, -1);
        if (!map.isFree(x, y))
            return distance;
        std::deque<std::pair<int, int>> queue;
        distance[static_cast<std::size_t>(y) * map.width + x] = 0;
        queue.emplace_back(x, y);
        const int dx[4] = {1, -1, 0, 0};
        const int dy[4] = {0, 0, 1, -1};
        while (!queue.empty())
        {
            const auto [cx, cy] = queue.front();
            queue.pop_front();
            const int d = distance[static_cast<std::size_t>(cy) * map.width + cx];
            for (int k = 0; k < 4; ++k)
            {
                const int nx = cx + dx[k];
                const int ny = cy + dy[k];
                if (!map.isFree(nx, ny))
                    continue;
                int& nd = distance[static_cast<std::size_t>(ny) * map.width + nx];
                if (nd < 0)
                {
                    nd = d + 1;
                    queue.emplace_back(nx, ny);
                }
            }
        }
        return distance;
    }

    GridMap generateGridMap(ScenarioRandom& random, int width, int height, int queryCount)
    {
        if (width < 16 || height < 16)
            throw InputError("grid2d", "map size must be at least 16 x 16");
        GridMap map;
        map.width = width;
        map.height = height;
        map.blocked.assign(static_cast<std::size_t>(width) * height, 0);
        fillRect(map, 0, 0, width - 1, 0);
        fillRect(map, 0, height - 1, width - 1, height - 1);
        fillRect(map, 0, 0, 0, height - 1);
        fillRect(map, width - 1, 0, width - 1, height - 1);

        // Room walls: vertical and horizontal, each with one or two doors of 2-4 cells.
        const int vertical = random.integer(1, 3);
        for (int i = 0; i < vertical; ++i)
        {
            const int x = random.integer(4, width - 5);
            fillRect(map, x, 0, x, height - 1);
            const int doors = random.integer(1, 2);
            for (int d = 0; d < doors; ++d)
            {
                const int y = random.integer(2, height - 6);
                clearRect(map, x, y, x, y + random.integer(1, 3));
            }
        }
        const int horizontal = random.integer(1, 3);
        for (int i = 0; i < horizontal; ++i)
        {
            const int y = random.integer(4, height - 5);
            fillRect(map, 0, y, width - 1, y);
            const int doors = random.integer(1, 2);
            for (int d = 0; d < doors; ++d)
            {
                const int x = random.integer(2, width - 6);
                clearRect(map, x, y, x + random.integer(1, 3), y);
            }
        }
        // Blocks (furniture, pillars).
        const int blocks = random.integer(width * height / 400, width * height / 150);
        for (int i = 0; i < blocks; ++i)
        {
            const int x = random.integer(1, width - 2);
            const int y = random.integer(1, height - 2);
            fillRect(map, x, y, x + random.integer(0, 4), y + random.integer(0, 4));
        }

        // Queries: a free start, then a goal drawn among the cells reachable from it, far enough.
        const int minimumSteps = (width + height) / 3;
        for (int attempt = 0; static_cast<int>(map.queries.size()) < queryCount && attempt < 100 * queryCount;
             ++attempt)
        {
            const int sx = random.integer(1, width - 2);
            const int sy = random.integer(1, height - 2);
            if (!map.isFree(sx, sy))
                continue;
            const std::vector<int> distance = gridStepDistances(map, sx, sy);
            std::vector<int> candidates;
            for (std::size_t c = 0; c < distance.size(); ++c)
                if (distance[c] >= minimumSteps)
                    candidates.push_back(static_cast<int>(c));
            if (candidates.empty())
                continue;
            const int goal = candidates[static_cast<std::size_t>(
                random.integer(0, static_cast<int>(candidates.size()) - 1))];
            map.queries.push_back({sx, sy, goal % width, goal / width});
        }
        if (static_cast<int>(map.queries.size()) < queryCount)
            throw InputError("grid2d", "could not draw " + std::to_string(queryCount) + " connected queries");
        return map;
    }
}  // namespace ompl_mgs
