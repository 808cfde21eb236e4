#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scenarios/ScenarioCatalog.h>
#include <ompl_mgs/scenarios/ScenarioMobile.h>
#include <ompl_mgs/scenarios/ScenarioPanda.h>

namespace ompl_mgs
{
    std::shared_ptr<const RobotModel> loadScenarioRobot(const ScenarioRobotInfo& info,
                                                        const std::string& sourceDir)
    {
        PackageResolver packages;
        for (const auto& [name, folder] : info.packages)
            packages.addPackage(name, sourceDir + "/" + folder);
        return RobotModel::load(sourceDir + "/" + info.urdf, sourceDir + "/" + info.srdf, packages);
    }

    ScenarioRobotInfo scenarioRobotInfo(ScenarioRobot robot)
    {
        ScenarioRobotInfo info;
        if (robot == ScenarioRobot::Panda)
        {
            info.name = "panda";
            info.urdf = "robots/panda/panda_mesh.urdf";
            info.srdf = "robots/panda/panda.srdf";
            info.packages = {{"panda", "robots/panda"}};
            info.armGroup = "panda_arm";
            info.endEffectorLink = "panda_hand";
            info.planningFrame = "panda_link0";
            info.readyPositions = {{"panda_joint1", 0.0},   {"panda_joint2", -0.785},
                                   {"panda_joint3", 0.0},   {"panda_joint4", -2.356},
                                   {"panda_joint5", 0.0},   {"panda_joint6", 1.571},
                                   {"panda_joint7", 0.785}, {"panda_finger_joint1", 0.035}};
        }
        else
        {
            info.name = "ridgeback_ur10e";
            info.urdf = "robots/ridgeback_ur10e/ridgeback_ur10e.urdf";
            info.srdf = "robots/ridgeback_ur10e/ridgeback_ur10e.srdf";
            info.armGroup = "mobile_manipulator";
            info.endEffectorLink = "tool0";
            info.planningFrame = "odom";
            info.readyPositions = {{"shoulder_pan_joint", 3.1416}, {"shoulder_lift_joint", -1.2},
                                   {"elbow_joint", 1.5},           {"wrist_1_joint", -1.9},
                                   {"wrist_2_joint", -1.5708},     {"wrist_3_joint", 0.0}};
            info.tuckedPositions = {{"shoulder_pan_joint", 3.1416}, {"shoulder_lift_joint", -1.3},
                                    {"elbow_joint", 2.8},           {"wrist_1_joint", -1.5},
                                    {"wrist_2_joint", -1.5708},     {"wrist_3_joint", 0.0}};
            info.baseVariables = {"base_x", "base_y", "base_theta"};
        }
        return info;
    }

    std::vector<std::string> scenarioNames()
    {
        return {"panda_shelf",   "panda_bin", "panda_cage",   "mm_passage",
                "mm_deep_shelf", "mm_table",  "mm_warehouse", "nav_xytheta"};
    }

    std::uint32_t scenarioStream(const std::string& name)
    {
        std::uint32_t hash = 2166136261u;
        for (const char c : name)
        {
            hash ^= static_cast<std::uint8_t>(c);
            hash *= 16777619u;
        }
        return hash;
    }

    ScenarioEnvironment makeScenarioEnvironment(const std::string& name, std::uint32_t seed,
                                                std::uint32_t index)
    {
        ScenarioRandom random(seed, scenarioStream(name), index);
        return makeScenarioEnvironment(name, random);
    }

    ScenarioEnvironment makeScenarioEnvironment(const std::string& name, ScenarioRandom& random)
    {
        const std::string panda = scenarioRobotInfo(ScenarioRobot::Panda).planningFrame;
        const std::string mobile = scenarioRobotInfo(ScenarioRobot::RidgebackUr10e).planningFrame;
        ScenarioEnvironment env;
        if (name == "panda_shelf")
            env = makePandaShelf(random, panda);
        else if (name == "panda_bin")
            env = makePandaBin(random, panda);
        else if (name == "panda_cage")
            env = makePandaCage(random, panda);
        else if (name == "mm_passage")
            env = makeMobilePassage(random, mobile);
        else if (name == "mm_deep_shelf")
            env = makeMobileDeepShelf(random, mobile);
        else if (name == "mm_table")
            env = makeMobileTable(random, mobile);
        else if (name == "mm_warehouse")
            env = makeMobileWarehouse(random, mobile);
        else if (name == "nav_xytheta")
            env = makeNavigationRoom(random, mobile);
        else
        {
            std::string known;
            for (const std::string& n : scenarioNames())
                known += (known.empty() ? "" : ", ") + n;
            throw InputError("scenario", "unknown scenario '" + name + "' (known: " + known + ")");
        }
        env.group = name == "nav_xytheta" ? "base" : scenarioRobotInfo(env.robot).armGroup;
        return env;
    }
}  // namespace ompl_mgs
