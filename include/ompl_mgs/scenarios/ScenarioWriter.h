#pragma once
// Writes generated problems in the MotionBenchMaker layout: OUT/NAME/sceneNNNN.yaml + requestNNNN.yaml with
// joint goals, OUT/NAME_pose/ the same scenes with pose goals (NNNN from 0001), and the 2D grid maps as
// OUT/grid2d/mapNNNN.grid. Stale sceneNNNN/requestNNNN/mapNNNN files of an earlier run are removed first, so
// a folder always holds exactly one generation.

#include <ompl_mgs/scenarios/ScenarioGrid2D.h>
#include <ompl_mgs/scenarios/ScenarioQueries.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// "0001" for 1: the NNNN of the file names.
    std::string scenarioFileNumber(std::uint32_t index);

    /// The folder of the joint-goal files and of the pose-goal files of a scenario under outDir.
    std::string scenarioJointFolder(const std::string& outDir, const std::string& scenario);
    std::string scenarioPoseFolder(const std::string& outDir, const std::string& scenario);

    /// Generates problems 1..count and writes them; progress (may be empty) is told each problem as written.
    /// @throws InputError (generation failure, unwritable folder)
    std::vector<ScenarioProblem> writeScenarioFolders(
        const ScenarioQueryGenerator& generator, std::uint32_t seed, std::uint32_t count,
        const std::string& outDir, const std::function<void(const ScenarioProblem&)>& progress = {});

    struct GridSetSettings
    {
        std::uint32_t maps{10};
        int width{64};
        int height{48};
        int queriesPerMap{10};
    };

    /// Writes OUT/grid2d/map0001.grid ... (map k drawn from ScenarioRandom(seed, scenarioStream("grid2d"),
    /// k)).
    std::vector<GridMap> writeGridFolder(std::uint32_t seed, const GridSetSettings& settings,
                                         const std::string& outDir);
}  // namespace ompl_mgs
