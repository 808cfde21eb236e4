// Figure 1 of the MGS paper, re-made: MGS and weighted A* with the same bound on an 8-connected 2D grid.
// Writes the states each planner expanded (MGS: with the sub-graph that expanded them) and both paths as CSV
// for scripts/figure1.py, and prints both expansion counts.
//
// Map format (benchmark_configs/figure1/map.txt): one row per line, y = row index, x = column; '#' blocked,
// '.' free, 'S' start, 'G' goal, 'R' a root (free); lines starting with ';' are comments.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/WAStar.h>
#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/LatticeGraph.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mgs;

namespace
{
    struct GridMap
    {
        int width = 0;
        int height = 0;
        std::vector<std::uint8_t> blocked;
        std::array<int, 2> start{-1, -1};
        std::array<int, 2> goal{-1, -1};
        std::vector<std::array<int, 2>> roots;

        bool isFree(int x, int y) const
        {
            return x >= 0 && y >= 0 && x < width && y < height && !blocked[std::size_t(y) * width + x];
        }
    };

    GridMap readMap(const std::string& file)
    {
        std::ifstream in(file);
        if (!in)
            throw InputError(file, "cannot open the map");
        GridMap map;
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line))
        {
            ++lineNo;
            if (line.empty() || line[0] == ';')
                continue;
            if (map.width == 0)
                map.width = static_cast<int>(line.size());
            if (static_cast<int>(line.size()) != map.width)
                throw InputError(file + ": line " + std::to_string(lineNo),
                                 "row of " + std::to_string(line.size()) + " cells, expected " +
                                     std::to_string(map.width));
            const int y = map.height++;
            for (int x = 0; x < map.width; ++x)
            {
                const char c = line[x];
                if (c == 'S')
                    map.start = {x, y};
                else if (c == 'G')
                    map.goal = {x, y};
                else if (c == 'R')
                    map.roots.push_back({x, y});
                else if (c != '.' && c != '#')
                    throw InputError(file + ": line " + std::to_string(lineNo),
                                     std::string("unknown cell '") + c + "' (valid: . # S G R)");
                map.blocked.push_back(c == '#' ? 1 : 0);
            }
        }
        if (map.start[0] < 0 || map.goal[0] < 0)
            throw InputError(file, "the map needs one 'S' and one 'G'");
        return map;
    }

    class MapValidityChecker : public ob::StateValidityChecker
    {
      public:
        MapValidityChecker(const ob::SpaceInformationPtr& si, const GridMap& map)
            : ob::StateValidityChecker(si), map_(map)
        {
        }
        bool isValid(const ob::State* state) const override
        {
            const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return map_.isFree(static_cast<int>(std::lround(v[0])), static_cast<int>(std::lround(v[1])));
        }

      private:
        const GridMap& map_;
    };

    std::vector<MotionPrimitive> eightConnected(bool uniform)
    {
        std::vector<MotionPrimitive> moves;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (dx != 0 || dy != 0)
                {
                    MotionPrimitive p;
                    p.delta = {dx, dy};
                    p.cost = uniform ? 1.0 : std::hypot(dx, dy);
                    moves.push_back(p);
                }
        return moves;
    }

    void writePath(std::ofstream& out, const std::string& planner, const ob::ProblemDefinitionPtr& pdef)
    {
        if (!pdef->hasExactSolution())
            return;
        const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            const double* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            out << planner << "," << v[0] << "," << v[1] << "\n";
        }
    }
}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"MGS vs weighted A* on the Figure 1 grid: expanded states per sub-graph, as CSV"};
    std::string mapFile = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/figure1/map.txt";
    std::string outDir = ".";
    double epsilon = 10.0;
    double connectRadius = -2.0;
    bool uniform = false;
    bool goalOnly = false;
    app.add_option("--map", mapFile, "ASCII map (. # S G R)");
    app.add_option("--out", outDir, "directory for figure1_expansions.csv and figure1_paths.csv");
    app.add_option("--epsilon", epsilon, "bound of both planners (MGS epsilon, WA* weight)");
    app.add_option("--connect-radius", connectRadius,
                   "MGS connect_radius in cells (< 0: infinite; default: MGS's)");
    app.add_flag("--uniform", uniform, "uniform edge costs (default: lengths 1 and sqrt 2)");
    app.add_flag("--goal-only", goalOnly, "ignore the map's roots (bidirectional MGS)");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    try
    {
        const GridMap map = readMap(mapFile);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, -0.5);
        bounds.setHigh(0, map.width - 0.5);
        bounds.setLow(1, -0.5);
        bounds.setHigh(1, map.height - 0.5);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<MapValidityChecker>(si, map));
        // 0.095 cells: no motion sample on a diagonal move's midpoint (which would round to a corner cell).
        si->setStateValidityCheckingResolution(0.095 / space->getMaximumExtent());
        si->setup();
        auto makeProblem = [&]()
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> s(space), g(space);
            s[0] = map.start[0];
            s[1] = map.start[1];
            g[0] = map.goal[0];
            g[1] = map.goal[1];
            pdef->setStartAndGoalStates(s, g, 1e-9);
            return pdef;
        };
        const auto moves = eightConnected(uniform);

        MGS mgs(si);
        mgs.setResolution("1");
        mgs.setPrimitives(moves);
        mgs.setGoalThreshold(0.0);
        mgs.setEpsilon(epsilon);
        mgs.setLogExpansions(true);
        if (connectRadius > -2.0)
            mgs.setConnectRadius(connectRadius);
        std::vector<std::vector<double>> roots;
        if (!goalOnly)
            for (const auto& r : map.roots)
                roots.push_back({double(r[0]), double(r[1])});
        mgs.setMaxSubgraphs(static_cast<unsigned int>(2 + roots.size()));
        if (!roots.empty())
            mgs.setFixedRoots(roots);
        auto mgsProblem = makeProblem();
        mgs.setProblemDefinition(mgsProblem);
        mgs.setup();
        const ob::PlannerStatus mgsStatus = mgs.solve(60.0);

        WAStar wastar(si);
        wastar.setResolution("1");
        wastar.setPrimitives(moves);
        wastar.setGoalThreshold(0.0);
        wastar.setWeight(epsilon);
        wastar.setLogExpansions(true);
        auto waProblem = makeProblem();
        wastar.setProblemDefinition(waProblem);
        wastar.setup();
        const ob::PlannerStatus waStatus = wastar.solve(60.0);

        std::ofstream expansions(outDir + "/figure1_expansions.csv");
        expansions << "planner,x,y,subgraph\n";
        const MgsSearch& search = *mgs.search();
        for (const auto& [node, graph] : search.expansionLog())
        {
            const double* v = search.nodes().values(node);
            expansions << "MGS," << v[0] << "," << v[1] << "," << graph << "\n";
        }
        for (NodeId node : wastar.search()->expansionLog())
        {
            const double* v = wastar.graph()->nodes().values(node);
            expansions << "WAStar," << v[0] << "," << v[1] << ",0\n";
        }
        std::ofstream paths(outDir + "/figure1_paths.csv");
        paths << "planner,x,y\n";
        writePath(paths, "MGS", mgsProblem);
        writePath(paths, "WAStar", waProblem);

        const MgsStats& st = search.stats();
        std::cout << "map " << mapFile << " (" << map.width << "x" << map.height << "), bound " << epsilon
                  << ", roots " << mgs.rootsSelected() << " (goal + " << roots.size() << " fixed)\n";
        std::cout << "MGS: " << mgsStatus.asString() << ", expansions " << st.expansions << " (anchor "
                  << st.anchorExpansions << ", connect " << st.connectExpansions << "), merges " << st.merges
                  << ", cost " << search.solutionCost() << "\n";
        const double waCost =
            waProblem->hasExactSolution()
                ? (uniform
                       ? double(waProblem->getSolutionPath()->as<og::PathGeometric>()->getStateCount() - 1)
                       : waProblem->getSolutionPath()->as<og::PathGeometric>()->length())
                : 0.0;
        std::cout << "WAStar: " << waStatus.asString() << ", expansions " << wastar.expansions() << ", cost "
                  << waCost << "\n";
        std::cout << "MGS expansions " << st.expansions << "\nWAStar expansions " << wastar.expansions()
                  << "\n";
        return mgsStatus == ob::PlannerStatus::EXACT_SOLUTION && waStatus == ob::PlannerStatus::EXACT_SOLUTION
                   ? 0
                   : 1;
    }
    catch (const InputError& e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
