// Every phase of our planners honours the termination condition (issue 17): MGS set up as mgs_plan and
// mgs_benchmark set it up (workspace root selection) stops in root selection when the condition fires, and
// the lattice planners stop before their first expansion. Not timed: a condition that is already true must
// end solve() with TIMEOUT before any root is mapped or any state expanded (counters, not clocks).

#include <ompl/base/PlannerData.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>

#include <catch2/catch.hpp>
#include <string>

using namespace ompl_mgs;

namespace
{
    /// The dense cage scene of the benchmark (its first query), on the Panda without meshes.
    std::shared_ptr<ProblemContext> cageQuery()
    {
        const std::string root = OMPL_MGS_SOURCE_DIR;
        ProblemFiles files;
        files.urdf = root + "/robots/panda/panda.urdf";
        files.srdf = root + "/robots/panda/panda.srdf";
        files.packages = {{"panda", root + "/robots/panda"}};
        files.scene = root + "/benchmark_configs/scenarios/panda_cage/scene0001.yaml";
        files.request = root + "/benchmark_configs/scenarios/panda_cage/request0001.yaml";
        return ProblemContext::load(files);
    }

    ompl::base::PlannerPtr plannerFor(const std::string& name, const std::shared_ptr<ProblemContext>& context,
                                      const std::vector<std::pair<std::string, std::string>>& params = {})
    {
        const PlannerRegistry registry = PlannerRegistry::withDefaults();
        ompl::base::PlannerPtr planner =
            makeRobotPlanner(registry, name, context->si, context.get(), RobotPlannerOptions(), params,
                             [](const std::string& key, const std::string&) { return "--param " + key; });
        planner->setProblemDefinition(context->makeProblemDefinition());
        planner->setup();
        return planner;
    }

    std::string property(const ompl::base::Planner& planner, const std::string& key)
    {
        ompl::base::PlannerData data(planner.getSpaceInformation());
        planner.getPlannerData(data);
        return data.properties.at(key);
    }
}  // namespace

TEST_CASE("MGS with workspace roots: a fired termination condition ends solve() before any root is mapped",
          "[setup][termination]")
{
    const auto context = cageQuery();
    REQUIRE(context->jointGoals.size() == 1);

    // Without a time limit the cage gives workspace roots (the dense scene the 0.05 s limits overran on).
    {
        const auto planner =
            plannerFor("MGS", context, {{"root_selection", "workspace"}, {"max_expansions", "1"}});
        const auto selector =
            std::dynamic_pointer_cast<WorkspaceRootSelector>(planner->as<MGS>()->getRootSelector());
        REQUIRE(selector);
        planner->solve(ompl::base::PlannerTerminationCondition([] { return false; }));
        CHECK(!selector->lastStats().stopped);
        CHECK(selector->lastStats().attractorsFound > 0);
        CHECK(planner->as<MGS>()->rootsSelected() > 1);
    }

    const auto planner = plannerFor("MGS", context, {{"root_selection", "workspace"}});
    auto* mgs = planner->as<MGS>();
    const auto selector = std::dynamic_pointer_cast<WorkspaceRootSelector>(mgs->getRootSelector());
    REQUIRE(selector);
    const ompl::base::PlannerStatus status =
        planner->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
    CHECK(status == ompl::base::PlannerStatus::TIMEOUT);
    CHECK(selector->lastStats().stopped);
    CHECK(selector->attractors().empty());  // no IK ran
    CHECK(selector->gridSeconds() == 0.0);  // the grid was not even built
    CHECK(mgs->rootsSelected() == 1);       // the goal state, which costs nothing
    CHECK(property(*planner, "expansions INTEGER") == "0");
}

TEST_CASE("WAStar, FocalSearch and MHAStar: a fired termination condition ends solve() at once",
          "[setup][termination]")
{
    const auto context = cageQuery();
    for (const char* name : {"WAStar", "FocalSearch", "MHAStar"})
    {
        INFO(name);
        const auto planner = plannerFor(name, context);
        const ompl::base::PlannerStatus status =
            planner->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
        CHECK(status == ompl::base::PlannerStatus::TIMEOUT);
        CHECK(property(*planner, "expansions INTEGER") == "0");
    }
}
