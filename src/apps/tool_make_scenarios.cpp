// tool_make_scenarios: regenerates the scenario problem folders (benchmark_configs/scenarios) bit for bit
// from their seed. See docs/scenarios.md.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/scenarios/ScenarioWriter.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>

int main(int argc, char** argv)
{
    CLI::App app{"Generates the scenario problem sets (MotionBenchMaker folders) and the 2D grid maps."};
    std::string out;
    std::vector<std::string> scenarios;
    std::uint32_t queries = 50;
    std::uint32_t seed = 1;
    std::string sourceDir = OMPL_MGS_SOURCE_DIR;
    ompl_mgs::GridSetSettings grid;
    ompl_mgs::ScenarioQuerySettings querySettings;
    bool quiet = false;
    app.add_option("--out", out, "output folder (one sub-folder per scenario)")->required();
    app.add_option("--scenario", scenarios,
                   "scenario to generate (repeatable; default: all of them and grid2d)");
    app.add_option("--queries", queries, "problems per scenario")->check(CLI::Range(1u, 10000u));
    app.add_option("--seed", seed, "seed of every generator");
    app.add_option("--source-dir", sourceDir, "the ompl_mgs tree the robots/ folder is read from");
    app.add_option("--grid-maps", grid.maps, "number of 2D grid maps")->check(CLI::Range(1u, 10000u));
    app.add_option(
        "--clearance", querySettings.clearance,
        "metres every link the group moves keeps from the world at each start and goal (checked as "
        "link padding; default 0.012, the committed sets; 0 = none)");
    app.add_flag("--quiet", quiet, "no progress output");
    CLI11_PARSE(app, argc, argv);

    if (scenarios.empty())
    {
        scenarios = ompl_mgs::scenarioNames();
        scenarios.push_back("grid2d");
    }
    try
    {
        std::map<std::string, std::shared_ptr<const ompl_mgs::RobotModel>> robots;
        for (const std::string& name : scenarios)
        {
            const auto begin = std::chrono::steady_clock::now();
            if (name == "grid2d")
            {
                ompl_mgs::writeGridFolder(seed, grid, out);
                if (!quiet)
                    std::cout << "grid2d: " << grid.maps << " maps" << std::endl;
                continue;
            }
            const ompl_mgs::ScenarioEnvironment probe = ompl_mgs::makeScenarioEnvironment(name, seed, 0);
            const ompl_mgs::ScenarioRobotInfo info = ompl_mgs::scenarioRobotInfo(probe.robot);
            auto& model = robots[info.name];
            if (!model)
                model = ompl_mgs::loadScenarioRobot(info, sourceDir);
            const ompl_mgs::ScenarioQueryGenerator generator(name, model, querySettings);
            std::size_t draws = 0;
            std::size_t rejected = 0;
            ompl_mgs::writeScenarioFolders(generator, seed, queries, out,
                                           [&](const ompl_mgs::ScenarioProblem& p)
                                           {
                                               draws += p.environmentsDrawn;
                                               rejected += p.clearanceRejections;
                                           });
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            if (!quiet)
            {
                std::cout << name << ": " << queries << " problems, " << draws << " environments drawn, ";
                if (querySettings.clearance > 0.0)
                    std::cout << rejected << " endpoints rejected for clearance " << querySettings.clearance
                              << " m, ";
                std::cout << seconds << " s" << std::endl;
            }
        }
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << "tool_make_scenarios: " << e.what() << std::endl;
        return 2;
    }
    return 0;
}
