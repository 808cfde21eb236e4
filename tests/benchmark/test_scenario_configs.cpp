// The scenario benchmark configurations load, point at the generated folders and hold the paper's protocol.

#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/QuerySet.h>
#include <ompl_mgs/scenarios/ScenarioGrid2D.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

using namespace ompl_mgs;

namespace
{
    const std::string CONFIGS = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/";

    std::vector<std::string> plannerNames(const BenchmarkConfig& config)
    {
        std::vector<std::string> names;
        for (const PlannerSpec& p : config.planners)
            names.push_back(p.name);
        return names;
    }

    const std::vector<std::string> PAPER_PLANNERS{"MGS", "WAStar", "MHAStar", "RRTConnect", "BiTRRT",
                                                  "PRM", "RRT",    "BiEST",   "RRTstar"};
}  // namespace

TEST_CASE("Every scenario configuration loads with its folders, 100 queries per set, 5 s and 5 runs")
{
    struct Expected
    {
        std::string file;
        std::string group;
        std::vector<std::string> sets;
    };
    const std::vector<Expected> expected{
        {"panda_shelf", "panda_arm", {"panda_shelf", "panda_shelf_pose"}},
        {"panda_bin", "panda_arm", {"panda_bin", "panda_bin_pose"}},
        {"panda_cage", "panda_arm", {"panda_cage", "panda_cage_pose"}},
        {"mm_passage", "mobile_manipulator", {"mm_passage", "mm_passage_pose"}},
        {"mm_deep_shelf", "mobile_manipulator", {"mm_deep_shelf", "mm_deep_shelf_pose"}},
        {"mm_table", "mobile_manipulator", {"mm_table", "mm_table_pose"}},
        {"mm_warehouse", "mobile_manipulator", {"mm_warehouse", "mm_warehouse_pose"}},
        {"nav_xytheta", "base", {"nav_xytheta"}},
        {"full", "panda_arm", {"panda_shelf", "panda_bin", "panda_cage"}}};
    for (const Expected& e : expected)
    {
        INFO(e.file);
        const BenchmarkConfig config = loadBenchmarkConfig(CONFIGS + e.file + ".yaml");
        CHECK(config.robot.group == e.group);
        CHECK(config.timeLimit == 5.0);
        CHECK(config.runs == 5u);
        CHECK(plannerNames(config) == PAPER_PLANNERS);
        std::vector<std::string> sets;
        for (const ProblemSetSpec& s : config.problemSets)
            sets.push_back(s.name);
        CHECK(sets == e.sets);
        const std::vector<QuerySpec> queries = listQueries(config);
        CHECK(queries.size() == 100 * e.sets.size());
        CHECK(queries.front().id == "0001");
        CHECK(queries.back().id == "0100");
    }
}

TEST_CASE("grid2d.yaml points at the generated maps")
{
    const YAML::Node root = YAML::LoadFile(CONFIGS + "grid2d.yaml");
    const std::string folder = CONFIGS + root["grid2d"]["maps"].as<std::string>();
    std::set<std::string> maps;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        maps.insert(entry.path().filename().string());
    REQUIRE(maps.size() == 10);
    CHECK(*maps.begin() == "map0001.grid");
    for (const std::string& m : maps)
    {
        const GridMap map = readGridMap(folder + "/" + m);
        CHECK(map.width == 64);
        CHECK(map.height == 48);
        CHECK(map.queries.size() == 10);
    }
    CHECK(root["grid2d"]["connectivity"].as<int>() == 8);
}
