// The set-up mgs_plan and mgs_benchmark share: the valid segment count factor on a query's space, and
// planners made, configured and given their parameters through one function.

#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>

#include <catch2/catch.hpp>

#include "support/InputErrorOf.h"

using namespace ompl_mgs;
using ompl_mgs::test::inputErrorOf;

namespace
{
    std::shared_ptr<ProblemContext> planarArm()
    {
        const std::string dir = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/planar_arm";
        auto robot = RobotModel::load(dir + "/planar_arm.urdf", dir + "/planar_arm.srdf");
        MotionPlanRequest request;
        request.groupName = "arm";
        return ProblemContext::build(robot, PlanningScene(), "scene.yaml", request, "request.yaml", "",
                                     PackageResolver());
    }
}  // namespace

TEST_CASE("The segment factor makes segments K times longer and checks the same states", "[setup]")
{
    ReplacedProjections replaced;
    const auto context = planarArm();
    ompl::base::StateSpace& space = *context->si->getStateSpace();
    const double segment = space.getLongestValidSegmentLength();
    ompl::base::ScopedState<> a(context->space), b(context->space);
    a = std::vector<double>{0.0, 0.0, 0.0};
    b = std::vector<double>{1.0, -0.5, 0.3};
    const unsigned int before = space.validSegmentCount(a.get(), b.get());

    applyValidSegmentCountFactor(*context, DEFAULT_VALID_SEGMENT_COUNT_FACTOR, replaced, "--factor");
    CHECK(space.getLongestValidSegmentLength() == Approx(8 * segment));
    CHECK(space.getValidSegmentCountFactor() == 8);
    // Segments of 8 steps: at most 7 states more per motion than before, never fewer.
    const unsigned int after = space.validSegmentCount(a.get(), b.get());
    CHECK(after >= before);
    CHECK(after < before + 8);
    CHECK(after % 8 == 0);

    CHECK(inputErrorOf([&] { applyValidSegmentCountFactor(*context, 0, replaced, "--factor"); }) ==
          "--factor: must be a whole number in [1, 1000], got 0");
    CHECK(inputErrorOf([&] { applyValidSegmentCountFactor(*context, 1001, replaced, "--factor"); }) ==
          "--factor: must be a whole number in [1, 1000], got 1001");
}

TEST_CASE("makeRobotPlanner configures, then applies the parameters with their source in messages", "[setup]")
{
    ReplacedProjections replaced;
    const auto context = planarArm();
    applyValidSegmentCountFactor(*context, 8, replaced, "f");
    const PlannerRegistry registry = PlannerRegistry::withDefaults();
    const auto where = [](const std::string& key, const std::string&)
    {
        return "cfg.yaml: planners[0].params." + key;
    };
    const ompl::base::PlannerPtr bitrrt =
        makeRobotPlanner(registry, "BiTRRT", context->si, context.get(), RobotPlannerOptions(),
                         {{"temp_change_factor", "0.2"}}, where);
    CHECK(bitrrt->as<ompl::geometric::BiTRRT>()->getTempChangeFactor() == 0.2);
    CHECK(inputErrorOf(
              [&]
              {
                  makeRobotPlanner(registry, "MGS", context->si, context.get(), RobotPlannerOptions(),
                                   {{"max_nodes", "-5"}}, where);
              })
              .rfind("cfg.yaml: planners[0].params.max_nodes: MGS parameter 'max_nodes' takes a whole number",
                     0) == 0);
    RobotPlannerOptions badLink;
    badLink.endEffectorLink = "nowhere";
    CHECK_THROWS_AS(makeRobotPlanner(registry, "MGS", context->si, context.get(), badLink, {}, where),
                    InputError);
}

TEST_CASE("The workspace grid's default voxel: 2 cm for an arm on a fixed base, 5 cm with a mobile base",
          "[setup]")
{
    const std::string robots = std::string(OMPL_MGS_SOURCE_DIR) + "/robots";
    const auto panda = RobotModel::load(robots + "/panda/panda.urdf", robots + "/panda/panda.srdf");
    CHECK(defaultWorkspaceVoxelSize(*panda, panda->group("panda_arm")) == ARM_VOXEL_SIZE);
    const auto mobile = RobotModel::load(robots + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                         robots + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
    CHECK(defaultWorkspaceVoxelSize(*mobile, mobile->group("mobile_manipulator")) == MOBILE_VOXEL_SIZE);
    // The arm alone, its base left where the start puts it: a fixed base again.
    CHECK(defaultWorkspaceVoxelSize(*mobile, mobile->group("ur_arm")) == ARM_VOXEL_SIZE);
    CHECK(ARM_VOXEL_SIZE == 0.02);
    CHECK(MOBILE_VOXEL_SIZE == 0.05);
}
