// Benchmark configuration: a full file parsed field by field, every kind of fault reported with file and
// field, MotionBenchMaker folders paired and ordered, query selection and shards.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/QuerySet.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace ompl_mgs;
namespace fs = std::filesystem;

namespace
{
    /// A scratch folder with a fake robot and a MotionBenchMaker-style problem folder.
    struct Scratch
    {
        fs::path dir;
        Scratch()
        {
            dir = fs::temp_directory_path() / ("mgs_bench_cfg_" + std::to_string(::getpid()));
            fs::remove_all(dir);
            fs::create_directories(dir / "robot");
            fs::create_directories(dir / "shelf");
            touch("robot/r.urdf");
            touch("robot/r.srdf");
            for (const char* f : {"scene0002.yaml", "request0002.yaml", "scene0010.yaml", "request0010.yaml",
                                  "scene0001.yaml", "request0001.yaml", "notes.txt"})
                touch(std::string("shelf/") + f);
        }
        ~Scratch() { fs::remove_all(dir); }
        void touch(const std::string& rel) const { std::ofstream(dir / rel) << "x\n"; }
        BenchmarkConfig parse(const std::string& text) const
        {
            return parseBenchmarkConfig(text, "cfg.yaml", dir.string());
        }
    };

    const std::string ROBOT = "robot: {urdf: robot/r.urdf, srdf: robot/r.srdf, group: arm}\n";
    const std::string MINIMAL = ROBOT + "problems: shelf\nplanners: [MGS, RRTConnect]\n";

    /// The InputError's where() for a configuration text.
    std::string whereOf(const Scratch& s, const std::string& text)
    {
        try
        {
            s.parse(text);
        }
        catch (const InputError& e)
        {
            return e.where();
        }
        return "(no error)";
    }
}  // namespace

TEST_CASE("a full configuration is read field by field")
{
    Scratch s;
    const BenchmarkConfig c = s.parse(R"(
robot:
  urdf: robot/r.urdf
  srdf: robot/r.srdf
  packages: {my_robot: robot}
  group: arm
  end_effector: hand
problems:
  - {name: shelf, folder: shelf}
  - name: table
    queries:
      - {scene: shelf/scene0001.yaml, request: shelf/request0001.yaml}
planners:
  - {name: MGS, params: {epsilon: 50, roots: workspace}}
  - {name: RRTConnect, label: RRTConnect_r05, params: {range: 0.5}}
time_limit: 2.5
runs: 3
max_memory: 1024
simplify: false
seed: 42
valid_segment_count_factor: 8
padding: 0.01
perturbation: {count: 4, size: 0.05, seed: 7}
time_parameterization: {dt: 0.05, velocity_scale: 0.5, default_acceleration: 3, acceleration_limits: {j1: 15}}
output: out/run1
)");
    CHECK(c.robot.urdf == (s.dir / "robot/r.urdf").string());
    REQUIRE(c.robot.packages.size() == 1);
    CHECK(c.robot.packages[0].first == "my_robot");
    CHECK(c.robot.packages[0].second == (s.dir / "robot").string());
    CHECK(c.robot.group == "arm");
    CHECK(c.robot.endEffector == "hand");
    REQUIRE(c.problemSets.size() == 2);
    CHECK(c.problemSets[0].name == "shelf");
    CHECK(c.problemSets[0].folder == (s.dir / "shelf").string());
    CHECK(c.problemSets[1].queries.size() == 1);
    REQUIRE(c.planners.size() == 2);
    CHECK(c.planners[0].label == "MGS");
    CHECK(c.planners[0].params ==
          std::vector<std::pair<std::string, std::string>>{{"epsilon", "50"}, {"roots", "workspace"}});
    CHECK(c.planners[1].label == "RRTConnect_r05");
    CHECK(c.timeLimit == 2.5);
    CHECK(c.runs == 3);
    CHECK(c.maxMemoryMb == 1024.0);
    CHECK_FALSE(c.simplify);
    CHECK(c.seed == 42);
    CHECK(c.validSegmentCountFactor == 8);
    CHECK(c.padding == 0.01);
    CHECK(c.perturbation.count == 4);
    CHECK(c.perturbation.size == 0.05);
    CHECK(c.perturbation.seed == 7);
    CHECK(c.timing.dt == 0.05);
    CHECK(c.timing.velocityScale == 0.5);
    CHECK(c.timing.defaultAcceleration == 3.0);
    CHECK(c.timing.accelerationLimits == std::vector<std::pair<std::string, double>>{{"j1", 15.0}});
    CHECK(c.output == (s.dir / "out/run1").string());
}

TEST_CASE("defaults: 5 s, 5 runs, simplification on, no perturbation")
{
    Scratch s;
    const BenchmarkConfig c = s.parse(MINIMAL);
    CHECK(c.timeLimit == 5.0);
    CHECK(c.runs == 5);
    CHECK(c.simplify);
    CHECK(c.perturbation.count == 0);
    CHECK(c.timing.dt == 0.1);
    CHECK(c.planners[1].name == "RRTConnect");
    CHECK(c.output.empty());
    CHECK(c.validSegmentCountFactor == 8);  // mgs_plan's default too (SegmentFactor.h)
    CHECK(c.padding == 0.0);
    CHECK(c.validity.states == StateCheck::Covers);
    CHECK(c.validity.motions == MotionCheck::Certified);
}

TEST_CASE("checking modes: state_check and motion_check")
{
    Scratch s;
    const BenchmarkConfig c = s.parse(MINIMAL + "state_check: fcl\nmotion_check: sampled\n");
    CHECK(c.validity.states == StateCheck::Fcl);
    CHECK(c.validity.motions == MotionCheck::Sampled);
    const BenchmarkConfig d = s.parse(MINIMAL + "state_check: covers\nmotion_check: certified\n");
    CHECK(d.validity.states == StateCheck::Covers);
    CHECK(d.validity.motions == MotionCheck::Certified);
    CHECK(whereOf(s, MINIMAL + "state_check: gjk\n") == "cfg.yaml: state_check (line 4)");
    CHECK(whereOf(s, MINIMAL + "motion_check: [sampled]\n") == "cfg.yaml: motion_check (line 4)");
    CHECK(whereOf(s, MINIMAL + "motion_check: everywhere\n") == "cfg.yaml: motion_check (line 4)");
}

TEST_CASE("faults name the file and the field")
{
    Scratch s;
    CHECK(whereOf(s, "planners: [MGS]\nproblems: shelf\n") == "cfg.yaml: robot");
    CHECK(whereOf(s, "robot: {srdf: robot/r.srdf, group: arm}\nproblems: shelf\nplanners: [MGS]\n")
              .rfind("cfg.yaml: robot.urdf", 0) == 0);
    CHECK(whereOf(s, "robot: {urdf: robot/none.urdf, group: arm}\nproblems: shelf\nplanners: [MGS]\n")
              .rfind("cfg.yaml: robot.urdf", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "runs: 0\n").rfind("cfg.yaml: runs", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "runs: two\n").rfind("cfg.yaml: runs", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "time_limit: -1\n") == "cfg.yaml: time_limit (line 4)");
    CHECK(whereOf(s, MINIMAL + "time_limt: 1\n").rfind("cfg.yaml: time_limt", 0) == 0);
    CHECK(whereOf(s, ROBOT + "problems: nowhere\nplanners: [MGS]\n").rfind("cfg.yaml: problems", 0) == 0);
    CHECK(whereOf(s, ROBOT + "problems: shelf\nplanners: []\n").rfind("cfg.yaml: planners", 0) == 0);
    CHECK(whereOf(s, ROBOT + "problems: shelf\nplanners: [MGS, MGS]\n").rfind("cfg.yaml: planners[1]", 0) ==
          0);
    CHECK(whereOf(s, ROBOT + "problems: shelf\nplanners: [{label: x}]\n").rfind("cfg.yaml: planners[0]", 0) ==
          0);
    CHECK(whereOf(s, ROBOT + "problems: shelf\nplanners: [{name: MGS, label: 'a b'}]\n")
              .rfind("cfg.yaml: planners[0].label", 0) == 0);
    CHECK(whereOf(s, ROBOT + "problems: [{scene: shelf/scene0001.yaml}]\nplanners: [MGS]\n")
              .rfind("cfg.yaml: problems[0].request", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "perturbation: {count: 3}\n").rfind("cfg.yaml: perturbation.size", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "time_parameterization: {dt: 0}\n")
              .rfind("cfg.yaml: time_parameterization.dt", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "valid_segment_count_factor: 0\n")
              .rfind("cfg.yaml: valid_segment_count_factor", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "padding: -0.01\n") == "cfg.yaml: padding (line 4)");
    CHECK(whereOf(s, MINIMAL + "padding: .inf\n") == "cfg.yaml: padding (line 4)");
    CHECK(whereOf(s, MINIMAL + "padding: 1cm\n").rfind("cfg.yaml: padding", 0) == 0);
    CHECK(whereOf(s, MINIMAL + "simplify: maybe\n").rfind("cfg.yaml: simplify", 0) == 0);
    // A key that is a mapping (found by fuzz_benchmark_config: yaml-cpp's conversion threw).
    CHECK(whereOf(s, ROBOT + "problems: shelf\nplanners: [{name: MGS, params: {{a: 1}: 2}}]\n") ==
          "cfg.yaml: planners[0].params (line 3)");
    CHECK(whereOf(s, MINIMAL + "{x: 1}: 2\n") == "cfg.yaml (line 4)");
    // Aliases that expand to a billion planners (a "billion laughs").
    std::string bomb = "x0: &x0 MGS\n";
    for (int level = 1; level <= 9; ++level)
    {
        bomb += "x" + std::to_string(level) + ": &x" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k)
            bomb += std::string(k ? ", " : "") + "*x" + std::to_string(level - 1);
        bomb += "]\n";
    }
    CHECK(whereOf(s, bomb + ROBOT + "problems: shelf\nplanners: *x9\n") == "cfg.yaml");
    // Values that overflow into nonsense: an instant timeout, an infinite padding.
    CHECK(whereOf(s, MINIMAL + "time_limit: 1e308\n") == "cfg.yaml: time_limit (line 4)");
    CHECK(whereOf(s, MINIMAL + "time_limit: 86401\n") == "cfg.yaml: time_limit (line 4)");
    CHECK(whereOf(s, MINIMAL + "padding: 1.7e308\n") == "cfg.yaml: padding (line 4)");
    CHECK(whereOf(s, MINIMAL + "padding: 2\n") == "cfg.yaml: padding (line 4)");
    CHECK(whereOf(s, MINIMAL + "valid_segment_count_factor: 1001\n") ==
          "cfg.yaml: valid_segment_count_factor (line 4)");
    CHECK(whereOf(s, "robot: [\n").rfind("cfg.yaml", 0) == 0);
    // A path component longer than the system allows (found by fuzz_benchmark_config: std::filesystem threw
    // "File name too long" out of the reader).
    const std::string longName(300, 't');
    CHECK(whereOf(s, ROBOT + "problems: [{name: p, folder: " + longName + "}]\nplanners: [MGS]\n")
              .rfind("cfg.yaml: problems[0]", 0) == 0);
    CHECK(whereOf(
              s, "robot: {urdf: robot/" + longName + ".urdf, group: arm}\nproblems: shelf\nplanners: [MGS]\n")
              .rfind("cfg.yaml: robot.urdf", 0) == 0);
    // A lone ',' (found by fuzz_request and fuzz_benchmark_config): yaml-cpp's parser then reports empty
    // documents for ever, and the alias check, which read documents until the last, never returned.
    CHECK(whereOf(s, ",\n").rfind("cfg.yaml", 0) == 0);
    CHECK(whereOf(s, "# a comment\n,\n" + MINIMAL).rfind("cfg.yaml", 0) == 0);
    CHECK_THROWS_AS(loadBenchmarkConfig((s.dir / "missing.yaml").string()), InputError);
}

TEST_CASE("a configuration path that is a folder or a device is refused before reading")
{
    Scratch s;
    try
    {
        loadBenchmarkConfig((s.dir / "shelf").string());
        FAIL("no exception");
    }
    catch (const InputError& e)
    {
        CHECK(std::string(e.what()) ==
              (s.dir / "shelf").string() + ": is a folder, not a benchmark configuration");
    }
    // /dev/zero would be read for ever.
    CHECK_THROWS_WITH(
        loadBenchmarkConfig("/dev/zero"),
        "/dev/zero: is not a regular file (a device, pipe or socket), not a benchmark configuration");
}

TEST_CASE("a MotionBenchMaker folder pairs scenes with requests in id order")
{
    Scratch s;
    const std::vector<QuerySpec> q = listQueries(s.parse(MINIMAL));
    REQUIRE(q.size() == 3);
    CHECK(q[0].id == "0001");
    CHECK(q[1].id == "0002");
    CHECK(q[2].id == "0010");
    CHECK(q[2].scene == (s.dir / "shelf/scene0010.yaml").string());
    CHECK(q[2].request == (s.dir / "shelf/request0010.yaml").string());
    CHECK(q[0].experimentName() == "shelf_0001");

    s.touch("shelf/scene0003.yaml");
    CHECK_THROWS_AS(listQueries(s.parse(MINIMAL)), InputError);
}

TEST_CASE("explicit pairs are numbered by position; selection and perturbed copies")
{
    Scratch s;
    const std::vector<QuerySpec> q =
        listQueries(s.parse(
            ROBOT + "problems:\n  - {scene: shelf/scene0002.yaml, request: shelf/request0002.yaml}\n"
                    "  - {scene: shelf/scene0001.yaml, request: shelf/request0001.yaml}\nplanners: [MGS]\n"));
    REQUIRE(q.size() == 2);
    CHECK(q[0].experimentName() == "queries_0001");
    CHECK(q[1].scene == (s.dir / "shelf/scene0001.yaml").string());

    const std::vector<QuerySpec> all = withPerturbedCopies(q, 2);
    REQUIRE(all.size() == 6);
    CHECK(all[1].experimentName() == "queries_0001_p01");
    CHECK(all[1].baseName() == "queries_0001");
    CHECK(all[3].experimentName() == "queries_0002");
    CHECK(firstQueriesPerScenario(all, 2).size() == 2);
}

TEST_CASE("shards are disjoint and cover every query")
{
    std::vector<QuerySpec> q;
    for (int i = 0; i < 7; ++i)
        q.push_back(QuerySpec{"s", std::to_string(i), "", "", 0});
    const Shard a = Shard::parse("0/3", "--shard"), b = Shard::parse("1/3", "--shard"),
                c = Shard::parse("2/3", "--shard");
    CHECK(a.select(q).size() == 3);
    CHECK(b.select(q).size() == 2);
    CHECK(c.select(q).size() == 2);
    CHECK(b.select(q)[1].id == "4");
    CHECK(Shard().select(q).size() == 7);
    CHECK_THROWS_AS(Shard::parse("3/3", "--shard"), InputError);
    CHECK_THROWS_AS(Shard::parse("1-3", "--shard"), InputError);
    CHECK_THROWS_AS(Shard::parse("0/0", "--shard"), InputError);
}
