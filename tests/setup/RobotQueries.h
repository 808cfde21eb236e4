#pragma once
// Scenario queries loaded as mgs_plan loads them, and planners set up as mgs_plan and mgs_benchmark set them
// up (makeRobotPlanner), for the set-up tests.

#include <ompl/base/PlannerData.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace setup_test
{
    /// The primitive Panda (robots/panda/panda.urdf) on a scene and request under benchmark_configs/.
    inline std::shared_ptr<ompl_mgs::ProblemContext> pandaQuery(const std::string& folder,
                                                                const std::string& number)
    {
        const std::string root = OMPL_MGS_SOURCE_DIR;
        ompl_mgs::ProblemFiles files;
        files.urdf = root + "/robots/panda/panda.urdf";
        files.srdf = root + "/robots/panda/panda.srdf";
        files.packages = {{"panda", root + "/robots/panda"}};
        files.scene = root + "/benchmark_configs/" + folder + "/scene" + number + ".yaml";
        files.request = root + "/benchmark_configs/" + folder + "/request" + number + ".yaml";
        return ompl_mgs::ProblemContext::load(files);
    }

    /// The meshed Panda (robots/panda/panda_mesh.urdf) with the benchmark's 1 cm padding, as mgs_plan
    /// --padding 0.01 loads it, on a generated scenario query (benchmark_configs/scenarios/SET).
    inline std::shared_ptr<ompl_mgs::ProblemContext> meshedPandaQuery(const std::string& set,
                                                                       const std::string& number)
    {
        const std::string root = OMPL_MGS_SOURCE_DIR;
        ompl_mgs::ProblemFiles files;
        files.urdf = root + "/robots/panda/panda_mesh.urdf";
        files.srdf = root + "/robots/panda/panda.srdf";
        files.packages = {{"panda", root + "/robots/panda"}};
        files.scene = root + "/benchmark_configs/scenarios/" + set + "/scene" + number + ".yaml";
        files.request = root + "/benchmark_configs/scenarios/" + set + "/request" + number + ".yaml";
        files.padding = 0.01;
        return ompl_mgs::ProblemContext::load(files);
    }

    inline ompl::base::PlannerPtr plannerFor(
        const std::string& name, const std::shared_ptr<ompl_mgs::ProblemContext>& context,
        const std::vector<std::pair<std::string, std::string>>& params = {},
        const std::string& endEffector = "")
    {
        const ompl_mgs::PlannerRegistry registry = ompl_mgs::PlannerRegistry::withDefaults();
        ompl_mgs::RobotPlannerOptions options;
        options.endEffectorLink = endEffector;
        ompl::base::PlannerPtr planner = ompl_mgs::makeRobotPlanner(
            registry, name, context->si, context.get(), options, params,
            [](const std::string& key, const std::string&) { return "--param " + key; });
        planner->setProblemDefinition(context->makeProblemDefinition());
        planner->setup();
        return planner;
    }

    inline std::string property(const ompl::base::Planner& planner, const std::string& key)
    {
        ompl::base::PlannerData data(planner.getSpaceInformation());
        planner.getPlannerData(data);
        return data.properties.at(key);
    }
}  // namespace setup_test
