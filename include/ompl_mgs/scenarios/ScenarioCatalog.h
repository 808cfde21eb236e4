#pragma once
// The named scenarios and the robots they use: one place that maps a scenario name to its generator, its
// robot files, planning group and end-effector link.

#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/scenarios/ScenarioEnvironment.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    struct ScenarioRobotInfo
    {
        std::string name;  ///< folder under robots/
        /// Relative to the source tree. The Panda's is the meshed model the benchmarks plan with, so that
        /// every start and goal is valid, with the required clearance, for the real link shapes.
        std::string urdf;
        std::string srdf;             ///< relative to the source tree
        std::string armGroup;         ///< the group of the reaching queries
        std::string endEffectorLink;  ///< the link of pose goals and IK targets
        std::string planningFrame;    ///< the frame obstacles are given in (the URDF root link)
        /// The arm's posture IK seeds start from (joint name, position).
        std::vector<std::pair<std::string, double>> readyPositions;
        /// Mobile robots: the folded arm of Tucked endpoints (empty for fixed arms).
        std::vector<std::pair<std::string, double>> tuckedPositions;
        /// Mobile robots: the base variables (x, y, heading), in that order (empty for fixed arms).
        std::vector<std::string> baseVariables;
        /// package:// names the URDF uses, with their folders relative to the source tree.
        std::vector<std::pair<std::string, std::string>> packages;
    };

    ScenarioRobotInfo scenarioRobotInfo(ScenarioRobot robot);

    /// The robot of info, loaded from the ompl_mgs tree at sourceDir (its packages resolved there).
    std::shared_ptr<const RobotModel> loadScenarioRobot(const ScenarioRobotInfo& info,
                                                        const std::string& sourceDir);

    /// Every scenario with robot queries, in a fixed order: panda_shelf, panda_bin, panda_cage, mm_passage,
    /// mm_deep_shelf, mm_table, mm_warehouse, nav_xytheta.
    std::vector<std::string> scenarioNames();

    /// The stream of random numbers of a scenario (FNV-1a of its name, so adding scenarios changes nothing).
    std::uint32_t scenarioStream(const std::string& name);

    /// A new instance of scenario `name` drawn from random (group set to the scenario's planning group).
    /// @throws InputError for an unknown name
    ScenarioEnvironment makeScenarioEnvironment(const std::string& name, ScenarioRandom& random);
    /// Instance `index` of scenario `name` for `seed`: the first environment ScenarioRandom(seed,
    /// scenarioStream(name), index) draws. @throws InputError for an unknown name
    ScenarioEnvironment makeScenarioEnvironment(const std::string& name, std::uint32_t seed,
                                                std::uint32_t index);
}  // namespace ompl_mgs
