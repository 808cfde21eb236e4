// The scenario generator's clearance requirement: every start and goal it writes, read back from the files,
// is valid with that clearance as link padding; without a clearance the problems are the unconstrained ones.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/scenarios/ScenarioQueries.h>
#include <ompl_mgs/scenarios/ScenarioWriter.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

using namespace ompl_mgs;
namespace fs = std::filesystem;

namespace
{
    std::shared_ptr<const RobotModel> pandaModel()
    {
        return loadScenarioRobot(scenarioRobotInfo(makeScenarioEnvironment("panda_shelf", 1, 1).robot),
                                 OMPL_MGS_SOURCE_DIR);
    }

    struct TempDir
    {
        fs::path path;
        TempDir()
        {
            std::string pattern = (fs::temp_directory_path() / "ompl_mgs_clearance_XXXXXX").string();
            REQUIRE(mkdtemp(pattern.data()) != nullptr);
            path = pattern;
        }
        ~TempDir() { fs::remove_all(path); }
    };

    std::shared_ptr<ProblemContext> readBack(const std::shared_ptr<const RobotModel>& model,
                                             const std::string& folder, const std::string& number,
                                             double padding)
    {
        const std::string scene = folder + "/scene" + number + ".yaml";
        const std::string request = folder + "/request" + number + ".yaml";
        return ProblemContext::build(model, readPlanningScene(scene), scene, readMotionPlanRequest(request),
                                     request, "", PackageResolver(), ProblemFiles().motionResolution,
                                     padding);
    }
}  // namespace

TEST_CASE("Generated starts and goals keep the required clearance", "[benchmark][scenarios][padding]")
{
    const auto model = pandaModel();
    const double clearance = 0.012;
    ScenarioQuerySettings settings;
    settings.clearance = clearance;
    const ScenarioQueryGenerator generator("panda_shelf", model, settings);
    TempDir out;
    const std::uint32_t count = 6;
    const std::vector<ScenarioProblem> problems =
        writeScenarioFolders(generator, 1, count, out.path.string());
    REQUIRE(problems.size() == count);
    int rejections = 0;
    const std::string folder = scenarioJointFolder(out.path.string(), "panda_shelf");
    for (std::uint32_t i = 1; i <= count; ++i)
    {
        CAPTURE(i);
        rejections += problems[i - 1].clearanceRejections;
        const auto padded = readBack(model, folder, scenarioFileNumber(i), clearance);
        REQUIRE(padded->jointGoals.size() == 1);
        CHECK(padded->checker->explainInvalid(padded->start.get()).value_or("valid") == "valid");
        CHECK(padded->checker->explainInvalid(padded->jointGoals[0].get()).value_or("valid") == "valid");
    }
    // The requirement was binding: some candidates valid without padding were turned down.
    CHECK(rejections > 0);
}

TEST_CASE("Without a clearance the generator draws the unconstrained problems",
          "[benchmark][scenarios][padding]")
{
    const auto model = pandaModel();
    ScenarioQuerySettings zero;
    zero.clearance = 0.0;
    const ScenarioQueryGenerator plain("panda_shelf", model, zero);
    // The default settings are the committed sets' clearance.
    CHECK(ScenarioQuerySettings().clearance == DEFAULT_SCENARIO_CLEARANCE);
    const ScenarioQueryGenerator byDefault("panda_shelf", model);
    ScenarioQuerySettings some;
    some.clearance = 0.012;
    const ScenarioQueryGenerator padded("panda_shelf", model, some);
    int differing = 0;
    for (std::uint32_t i = 1; i <= 6; ++i)
    {
        const ScenarioProblem a = plain.generate(1, i);
        CHECK(a.clearanceRejections == 0);
        const ScenarioProblem c = padded.generate(1, i);
        const ScenarioProblem b = byDefault.generate(1, i);
        CHECK(motionPlanRequestToYaml(b.jointRequest) == motionPlanRequestToYaml(c.jointRequest));
        CHECK(planningSceneToYaml(b.scene) == planningSceneToYaml(c.scene));
        differing += (c.start != a.start || c.goal != a.goal) ? 1 : 0;
        // Each problem is a function of (seed, index) with the clearance too.
        CHECK(padded.generate(1, i).start == c.start);
    }
    CHECK(differing > 0);
}

TEST_CASE("A negative or non-finite clearance is an InputError", "[benchmark][scenarios][padding]")
{
    const auto model = pandaModel();
    for (const double bad : {-0.001, std::nan(""), HUGE_VAL})
    {
        ScenarioQuerySettings settings;
        settings.clearance = bad;
        try
        {
            ScenarioQueryGenerator("panda_shelf", model, settings);
            FAIL("no InputError for clearance " << bad);
        }
        catch (const InputError& e)
        {
            CHECK(e.where() == "clearance");
        }
    }
}
