// The benchmark's fine re-check with padding: a path planned in a padded space is judged in the unpadded
// space of the same query (PathMeasurement::recheckSpace), so a motion that keeps 5 mm from a box passes
// although 1 cm of padding rejects it.

#include <ompl_mgs/path/GroupJointLimits.h>
#include <ompl_mgs/benchmark/RunProperties.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <catch2/catch.hpp>

#include "scene/TinyArm.h"

using namespace ompl_mgs;

namespace
{
    std::shared_ptr<ProblemContext> armContext(double padding, double boxGap)
    {
        // The tiny arm straight along x (link3's far face at x = 1.4); a 0.1 m cube boxGap beyond it.
        PlanningScene scene;
        SceneObject box;
        box.id = "box";
        box.primitives.push_back({SolidPrimitive::Type::Box, {0.1, 0.1, 0.1}});
        Pose at;
        at.position = Eigen::Vector3d(1.4 + boxGap + 0.05, 0.0, 0.11);
        box.primitivePoses.push_back(at);
        scene.objects.push_back(box);
        MotionPlanRequest request;
        request.groupName = "arm";
        return ProblemContext::build(ompl_mgs_test::tinyArm(), scene, "scene.yaml", request, "request.yaml",
                                     "", PackageResolver(), ProblemFiles().motionResolution, padding);
    }

    /// path_valid_fine of the path from the straight arm to joint1 = 0.3, planned in `planned`.
    std::string validFine(const ProblemContext& planned, const ompl::base::SpaceInformationPtr& recheck)
    {
        ompl::geometric::SimpleSetup setup(planned.si);
        ompl::base::ScopedState<> from(planned.space);
        ompl::base::ScopedState<> to(planned.space);
        for (unsigned int i = 0; i < 3; ++i)
            from[i] = to[i] = 0.0;
        to[0] = 0.3;
        setup.setStartAndGoalStates(from, to);
        auto path = std::make_shared<ompl::geometric::PathGeometric>(planned.si, from.get(), to.get());
        setup.getProblemDefinition()->addSolutionPath(path);
        REQUIRE(setup.haveExactSolutionPath());

        PathMeasurement measurement;
        measurement.limits =
            groupJointLimits(*planned.robot, planned.group, *planned.space, TimingSpec(), "");
        measurement.recheckSpace = recheck;
        ompl::tools::Benchmark::RunProperties run;
        addPathProperties(setup, measurement, run);
        REQUIRE(run.count(runprop::VALID_FINE) == 1);
        return run[runprop::VALID_FINE];
    }
}  // namespace

TEST_CASE("With padding the fine re-check judges paths against the real robot", "[benchmark][padding]")
{
    // 5 mm from the box at the start, farther along the motion.
    const auto padded = armContext(0.01, 0.005);
    const auto unpadded = armContext(0.0, 0.005);
    CHECK_FALSE(padded->checker->isValid(padded->start.get()));
    CHECK(unpadded->checker->isValid(unpadded->start.get()));
    CHECK(validFine(*padded, nullptr) == "0");       // re-checked in the planning (padded) space
    CHECK(validFine(*padded, unpadded->si) == "1");  // re-checked against the real link
    CHECK(validFine(*unpadded, nullptr) == "1");

    // A box the start touches fails in both spaces.
    const auto touchingPadded = armContext(0.01, -0.001);
    const auto touching = armContext(0.0, -0.001);
    CHECK(validFine(*touchingPadded, touching->si) == "0");
}
