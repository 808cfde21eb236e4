#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioWriter.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

namespace ompl_mgs
{
    namespace fs = std::filesystem;

    namespace
    {
        /// Creates the folder and removes the generated files of an earlier run (nothing else).
        void prepareFolder(const std::string& folder, const std::regex& generated)
        {
            std::error_code error;
            fs::create_directories(folder, error);
            if (error || !fs::is_directory(folder))
                throw InputError(folder, "cannot create the folder");
            std::vector<fs::path> stale;
            for (const fs::directory_entry& entry : fs::directory_iterator(folder))
                if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), generated))
                    stale.push_back(entry.path());
            for (const fs::path& p : stale)
                fs::remove(p);
        }

        void writeText(const std::string& path, const std::string& text)
        {
            std::ofstream out(path, std::ios::binary);
            out << text;
            if (!out)
                throw InputError(path, "cannot write file");
        }
    }  // namespace

    std::string scenarioFileNumber(std::uint32_t index)
    {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%04u", static_cast<unsigned>(index));
        return buffer;
    }

    std::string scenarioJointFolder(const std::string& outDir, const std::string& scenario)
    {
        return (fs::path(outDir) / scenario).string();
    }

    std::string scenarioPoseFolder(const std::string& outDir, const std::string& scenario)
    {
        return (fs::path(outDir) / (scenario + "_pose")).string();
    }

    std::vector<ScenarioProblem> writeScenarioFolders(
        const ScenarioQueryGenerator& generator, std::uint32_t seed, std::uint32_t count,
        const std::string& outDir, const std::function<void(const ScenarioProblem&)>& progress)
    {
        const std::regex generated("(scene|request)[0-9]+\\.yaml");
        const std::string jointFolder = scenarioJointFolder(outDir, generator.scenario());
        const std::string poseFolder = scenarioPoseFolder(outDir, generator.scenario());
        prepareFolder(jointFolder, generated);
        std::vector<ScenarioProblem> problems;
        for (std::uint32_t index = 1; index <= count; ++index)
        {
            ScenarioProblem problem = generator.generate(seed, index);
            const std::string number = scenarioFileNumber(index);
            const std::string sceneText = planningSceneToYaml(problem.scene);
            writeText((fs::path(jointFolder) / ("scene" + number + ".yaml")).string(), sceneText);
            writeText((fs::path(jointFolder) / ("request" + number + ".yaml")).string(),
                      motionPlanRequestToYaml(problem.jointRequest));
            if (!problem.poseRequest.groupName.empty())
            {
                if (index == 1)
                    prepareFolder(poseFolder, generated);
                writeText((fs::path(poseFolder) / ("scene" + number + ".yaml")).string(), sceneText);
                writeText((fs::path(poseFolder) / ("request" + number + ".yaml")).string(),
                          motionPlanRequestToYaml(problem.poseRequest));
            }
            if (progress)
                progress(problem);
            problems.push_back(std::move(problem));
        }
        return problems;
    }

    std::vector<GridMap> writeGridFolder(std::uint32_t seed, const GridSetSettings& settings,
                                         const std::string& outDir)
    {
        const std::string folder = (fs::path(outDir) / "grid2d").string();
        prepareFolder(folder, std::regex("map[0-9]+\\.grid"));
        std::vector<GridMap> maps;
        for (std::uint32_t k = 1; k <= settings.maps; ++k)
        {
            ScenarioRandom random(seed, scenarioStream("grid2d"), k);
            GridMap map = generateGridMap(random, settings.width, settings.height, settings.queriesPerMap);
            writeGridMap(map, (fs::path(folder) / ("map" + scenarioFileNumber(k) + ".grid")).string());
            maps.push_back(std::move(map));
        }
        return maps;
    }
}  // namespace ompl_mgs
