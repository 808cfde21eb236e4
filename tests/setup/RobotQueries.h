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
    /// The Panda of robots/panda (urdf: "panda.urdf", primitives, or "panda_mesh.urdf") on the scene and
    /// request numbered `number` in benchmark_configs/FOLDER.
    inline std::shared_ptr<ompl_mgs::ProblemContext> pandaQueryWith(const std::string& urdf, const std::string& folder,
                                                                    const std::string& number, double padding)
    {
        const std::string root = OMPL_MGS_SOURCE_DIR;
        ompl_mgs::ProblemFiles files;
        files.urdf = root + "/robots/panda/" + urdf;
        files.srdf = root + "/robots/panda/panda.srdf";
        files.packages = {{"panda", root + "/robots/panda"}};
        files.scene = root + "/benchmark_configs/" + folder + "/scene" + number + ".yaml";
        files.request = root + "/benchmark_configs/" + folder + "/request" + number + ".yaml";
        files.padding = padding;
        return ompl_mgs::ProblemContext::load(files);
    }

    /// The primitive Panda (robots/panda/panda.urdf) on a scene and request under benchmark_configs/.
    inline std::shared_ptr<ompl_mgs::ProblemContext> pandaQuery(const std::string& folder,
                                                                const std::string& number)
    {
        return pandaQueryWith("panda.urdf", folder, number, 0.0);
    }

    /// The meshed Panda with the benchmark's 1 cm padding, as mgs_plan --padding 0.01 loads it, on a
    /// generated scenario query (benchmark_configs/scenarios/SET).
    inline std::shared_ptr<ompl_mgs::ProblemContext> meshedPandaQuery(const std::string& set,
                                                                       const std::string& number)
    {
        return pandaQueryWith("panda_mesh.urdf", "scenarios/" + set, number, 0.01);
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
