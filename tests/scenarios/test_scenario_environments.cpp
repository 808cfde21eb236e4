// Scenario generators, data only: the random streams, the scene builder, every environment (determinism,
// well-formed geometry and task regions in free space) and the 2D grid maps (format, BFS, connected queries).

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/scenarios/ScenarioGrid2D.h>
#include <ompl_mgs/scenarios/ScenarioRandom.h>
#include <ompl_mgs/scenarios/ScenarioSceneBuilder.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace ompl_mgs;

namespace
{
    /// Whether point lies strictly inside an axis-aligned box primitive of the scene (unrotated boxes only).
    bool insideStructure(const PlanningScene& scene, const Eigen::Vector3d& point,
                         const std::string& idPrefix)
    {
        for (const SceneObject& o : scene.objects)
        {
            if (o.id.rfind(idPrefix, 0) != 0)
                continue;
            for (std::size_t i = 0; i < o.primitives.size(); ++i)
            {
                const SolidPrimitive& p = o.primitives[i];
                if (p.type != SolidPrimitive::Type::Box)
                    continue;
                const Eigen::Vector3d c = o.primitivePoses[i].position;
                const Eigen::Vector3d h(0.5 * p.dimensions[0], 0.5 * p.dimensions[1], 0.5 * p.dimensions[2]);
                if (((point - c).cwiseAbs().array() < h.array()).all())
                    return true;
            }
        }
        return false;
    }
}  // namespace

TEST_CASE("ScenarioRandom: same seeds give the same stream, other seeds another")
{
    ScenarioRandom a(7, 3, 1), b(7, 3, 1), c(7, 3, 2), d(8, 3, 1);
    bool differsC = false, differsD = false;
    for (int i = 0; i < 100; ++i)
    {
        const double x = a.uniform01();
        REQUIRE(x == b.uniform01());
        differsC = differsC || x != c.uniform01();
        differsD = differsD || x != d.uniform01();
    }
    CHECK(differsC);
    CHECK(differsD);
}

TEST_CASE("ScenarioRandom: ranges and frequencies")
{
    ScenarioRandom random(1, 2, 3);
    std::vector<int> counts(5, 0);
    double sum = 0.0;
    constexpr int N = 50000;
    for (int i = 0; i < N; ++i)
    {
        const double u = random.uniform01();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        sum += u;
        const int k = random.integer(-2, 2);
        REQUIRE(k >= -2);
        REQUIRE(k <= 2);
        ++counts[static_cast<std::size_t>(k + 2)];
        const double v = random.uniform(0.25, 0.5);
        REQUIRE(v >= 0.25);
        REQUIRE(v < 0.5);
    }
    CHECK(sum / N == Approx(0.5).margin(0.01));
    for (const int c : counts)
        CHECK(c == Approx(N / 5).epsilon(0.05));
    CHECK(random.integer(4, 4) == 4);
    CHECK(random.integer(5, 4) == 5);
    CHECK(random.uniform(1.0, 1.0) == 1.0);
}

TEST_CASE("ScenarioSceneBuilder rounds to millimetres and places cylinders by their base")
{
    ScenarioSceneBuilder builder("test", "panda_link0");
    builder.addAlignedBox("a", {0.10004, -0.2, 0.0}, {0.3, 0.2, 0.0504});
    builder.addCylinder("b", {0.5, 0.5, 0.1}, 0.2, 0.03);
    builder.addBox("a", {0.0, 0.0, 1.0}, {0.1, 0.1, 0.1}, 3.14159265358979 / 2.0);
    const PlanningScene& scene = builder.scene();
    REQUIRE(scene.objects.size() == 2);
    const SceneObject& a = scene.objects[0];
    CHECK(a.id == "a");
    CHECK(a.frameId == "panda_link0");
    REQUIRE(a.primitives.size() == 2);
    CHECK(a.primitives[0].dimensions == std::vector<double>{0.2, 0.4, 0.05});
    CHECK(a.primitivePoses[0].position.x() == 0.2);
    CHECK(a.primitivePoses[0].position.y() == 0.0);
    CHECK(a.primitivePoses[0].position.z() == 0.025);
    // Yaw rounded to 1.571 rad.
    CHECK(a.primitivePoses[1].orientation.z() == std::sin(0.5 * 1.571));
    CHECK(a.primitivePoses[1].orientation.w() == std::cos(0.5 * 1.571));
    const SceneObject& b = scene.objects[1];
    CHECK(b.primitives[0].type == SolidPrimitive::Type::Cylinder);
    CHECK(b.primitives[0].dimensions == std::vector<double>{0.2, 0.03});
    CHECK(b.primitivePoses[0].position.z() == 0.2);
    CHECK_THROWS_AS(builder.addBox("c", {0, 0, 0}, {0.1, 0.0004, 0.1}), InputError);
}

TEST_CASE("Scenario catalog: names, streams and unknown names")
{
    const std::vector<std::string> names = scenarioNames();
    CHECK(names.size() == 8);
    std::set<std::uint32_t> streams;
    for (const std::string& n : names)
        streams.insert(scenarioStream(n));
    CHECK(streams.size() == names.size());
    // FNV-1a of "a" (published test vector).
    CHECK(scenarioStream("a") == 0xe40c292cu);
    CHECK_THROWS_AS(makeScenarioEnvironment("panda_kitchen", 1, 1), InputError);
}

TEST_CASE("Every environment is deterministic, well formed, and its task regions are free of its structure")
{
    for (const std::string& name : scenarioNames())
    {
        INFO(name);
        std::set<std::string> texts;
        for (std::uint32_t index = 1; index <= 20; ++index)
        {
            const ScenarioEnvironment env = makeScenarioEnvironment(name, 1, index);
            const std::string yaml = planningSceneToYaml(env.scene);
            REQUIRE(yaml == planningSceneToYaml(makeScenarioEnvironment(name, 1, index).scene));
            texts.insert(yaml);
            REQUIRE(parsePlanningScene(yaml, "generated") == env.scene);
            CHECK(env.scenario == name);
            CHECK(!env.group.empty());
            REQUIRE(!env.scene.objects.empty());
            for (const SceneObject& o : env.scene.objects)
            {
                REQUIRE(o.primitives.size() == o.primitivePoses.size());
                for (const SolidPrimitive& p : o.primitives)
                    for (const double d : p.dimensions)
                        REQUIRE(d > 0.0);
            }
            for (const ScenarioEndpoint* e : {&env.start, &env.goal})
            {
                REQUIRE(!e->regions.empty());
                for (const ScenarioBox& r : e->regions)
                {
                    REQUIRE(r.valid());
                    const Eigen::Vector3d center = 0.5 * (r.lower + r.upper);
                    // Reach targets never lie inside walls, boards or beams; base regions (rooms, which hold
                    // furniture) never inside walls.
                    if (e->kind == ScenarioEndpoint::Kind::Tucked)
                        for (const char* structure : {"wall", "beam"})
                            CHECK_FALSE(insideStructure(env.scene, {center.x(), center.y(), 0.1}, structure));
                    else
                        for (const char* structure : {"shelf", "cage", "bin", "wall", "beam", "table"})
                            CHECK_FALSE(insideStructure(env.scene, center, structure));
                }
            }
        }
        // Twenty instances, twenty different scenes.
        CHECK(texts.size() == 20);
    }
}

TEST_CASE("Grid maps: hand-made file, exact BFS distances and errors naming the line")
{
    const std::string text =
        "# test\n"
        "grid2d 1\n"
        "size 5 3\n"
        "query 0 0 4 0\n"
        "map\n"
        "..#..\n"
        "..#..\n"
        ".....\n";
    const GridMap map = parseGridMap(text, "t.grid");
    CHECK(map.width == 5);
    CHECK(map.height == 3);
    REQUIRE(map.queries.size() == 1);
    CHECK(map.queries[0] == GridQuery{0, 0, 4, 0});
    CHECK_FALSE(map.isFree(2, 0));
    CHECK(map.isFree(2, 2));
    CHECK_FALSE(map.isFree(5, 0));
    const std::vector<int> d = gridStepDistances(map, 0, 0);
    CHECK(d[4] == 8);  // down two, across four, up two
    CHECK(d[2] == -1);
    CHECK(d[2 * 5 + 2] == 4);
    REQUIRE(parseGridMap(gridMapToText(map), "again") == map);

    auto errorOf = [](const std::string& t)
    {
        try
        {
            parseGridMap(t, "bad.grid");
        }
        catch (const InputError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(errorOf("grid2d 2\n") == "bad.grid: line 1: expected the header 'grid2d 1'");
    CHECK(errorOf("grid2d 1\nsize 3 1\nmap\n..\n") == "bad.grid: line 4: row of 2 cells, size says 3");
    CHECK(errorOf("grid2d 1\nsize 3 1\nmap\n.x.\n") ==
          "bad.grid: line 4: cell character 'x' (use '.' or '#')");
    CHECK(errorOf("grid2d 1\nsize 3 1\nquery 0 0 1\nmap\n...\n") == "bad.grid: line 3: expected 4 integers");
    CHECK(errorOf("grid2d 1\nsize 3 1\nquery 0 0 1 0\nmap\n.#.\n") ==
          "bad.grid: query 1: start or goal outside the map or blocked");
    CHECK(errorOf("grid2d 1\nsize 3 2\nmap\n...\n") == "bad.grid: line 5: map has 1 rows, size says 2");
    CHECK(errorOf("") == "bad.grid: empty file (expected 'grid2d 1')");
}

TEST_CASE("Generated grid maps: deterministic, walled, every query connected and long")
{
    for (std::uint32_t k = 1; k <= 5; ++k)
    {
        ScenarioRandom a(1, scenarioStream("grid2d"), k), b(1, scenarioStream("grid2d"), k);
        const GridMap map = generateGridMap(a, 64, 48, 10);
        REQUIRE(gridMapToText(map) == gridMapToText(generateGridMap(b, 64, 48, 10)));
        REQUIRE(map.queries.size() == 10);
        for (int x = 0; x < 64; ++x)
            REQUIRE((!map.isFree(x, 0) && !map.isFree(x, 47)));
        for (const GridQuery& q : map.queries)
        {
            const std::vector<int> d = gridStepDistances(map, q.startX, q.startY);
            CHECK(d[static_cast<std::size_t>(q.goalY) * 64 + q.goalX] >= (64 + 48) / 3);
        }
    }
    ScenarioRandom r(1, 1, 1);
    CHECK_THROWS_AS(generateGridMap(r, 8, 64, 1), InputError);
}
