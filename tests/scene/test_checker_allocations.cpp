// A validity check allocates no memory of its own once its scratch set exists: forward kinematics, placing
// the robot's FCL objects, the broadphase queries and the scratch pool. FCL's narrow phase does allocate for
// some shape pairs (box-box contacts, every GJK call through libccd, box-mesh bounding), so the exact test
// uses pairs FCL solves analytically (robot boxes against world spheres); the Panda test records FCL's count.
//
// Counting needs the global operator new replaced in this test executable; the counter only counts on the
// thread that turned counting on, so other tests are unaffected.

#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "scene/TinyArm.h"

namespace
{
    thread_local bool countingAllocations = false;
    thread_local long allocationCount = 0;
}  // namespace

// AddressSanitizer owns the allocator; there the replacement is left out and the tests only warn.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool allocationCounting = false;
#else
constexpr bool allocationCounting = true;
void* operator new(std::size_t size)
{
    if (countingAllocations)
        ++allocationCount;
    if (void* p = std::malloc(size == 0 ? 1 : size))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}
#endif

using namespace ompl_mgs;

namespace
{
    /// Allocations made by isValid over the states, after one warm-up call; also returns how many were valid.
    long allocationsOfChecks(const ProblemContext& ctx, const std::vector<ompl::base::ScopedState<>>& states,
                             long& validCount)
    {
        if (!allocationCounting)
            WARN("allocation counting is off under AddressSanitizer");
        ctx.checker->isValid(states.front().get());
        validCount = 0;
        countingAllocations = true;
        allocationCount = 0;
        for (const auto& state : states)
            validCount += ctx.checker->isValid(state.get()) ? 1 : 0;
        countingAllocations = false;
        return allocationCount;
    }

    std::vector<ompl::base::ScopedState<>> spreadStates(const ProblemContext& ctx, std::size_t count)
    {
        // A deterministic spread over the bounds (no RNG needed).
        std::vector<ompl::base::ScopedState<>> states;
        const auto& variables = ctx.group.variables;
        for (std::size_t i = 0; i < count; ++i)
        {
            ompl::base::ScopedState<> state(ctx.space);
            for (std::size_t k = 0; k < variables.size(); ++k)
            {
                const auto v = static_cast<std::size_t>(variables[k]);
                const double t =
                    0.5 + 0.5 * std::sin(0.7 * static_cast<double>(i) * static_cast<double>(k + 1) + k);
                state[k] = ctx.robot->variableLower(v) +
                           t * (ctx.robot->variableUpper(v) - ctx.robot->variableLower(v));
            }
            states.push_back(state);
        }
        return states;
    }

    const char* const shelfScene = R"(
world:
  collision_objects:
    - id: shelf
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [0.4, 0.8, 0.02]}
        - {type: box, dimensions: [0.4, 0.8, 0.02]}
        - {type: box, dimensions: [0.4, 0.02, 0.8]}
        - {type: cylinder, dimensions: [0.8, 0.05]}
        - {type: sphere, dimensions: [0.1]}
      primitive_poses:
        - {position: [0.6, 0, 0.3], orientation: [0, 0, 0, 1]}
        - {position: [0.6, 0, 0.7], orientation: [0, 0, 0, 1]}
        - {position: [0.6, 0.4, 0.5], orientation: [0, 0, 0, 1]}
        - {position: [-0.5, 0.3, 0.4], orientation: [0, 0, 0, 1]}
        - {position: [0.3, -0.5, 0.5], orientation: [0, 0, 0, 1]}
)";
}  // namespace

TEST_CASE("isValid allocates nothing after warm-up (boxes against spheres)", "[scene][checker][allocation]")
{
    // Spheres along the arm's reach; box-sphere is analytic in FCL.
    PlanningScene scene;
    SceneObject balls;
    balls.id = "balls";
    for (int i = 0; i < 6; ++i)
    {
        balls.primitives.push_back({SolidPrimitive::Type::Sphere, {0.08}});
        Pose at;
        at.position = Eigen::Vector3d(0.9 * std::cos(1.1 * i), 0.9 * std::sin(1.1 * i), 0.11);
        balls.primitivePoses.push_back(at);
    }
    scene.objects.push_back(balls);
    MotionPlanRequest request;
    request.groupName = "arm";
    const auto ctx = ProblemContext::build(ompl_mgs_test::tinyArm(), scene, "scene", request, "request", "",
                                           PackageResolver());
    // Elbow and wrist within +-1.2 rad keep link3's bounding box away from link1's: no box-box narrow phase.
    std::vector<ompl::base::ScopedState<>> states;
    for (int i = 0; i < 300; ++i)
    {
        ompl::base::ScopedState<> state(ctx->space);
        state[0] = -3.0 + 0.02 * i;
        state[1] = 1.2 * std::sin(0.37 * i);
        state[2] = 1.2 * std::cos(0.11 * i);
        states.push_back(state);
    }
    long valid = 0;
    CHECK(allocationsOfChecks(*ctx, states, valid) == 0);
    CHECK(valid > 30);  // both outcomes occur
    CHECK(valid < 270);

    // Motions between them, certified (the default) and at the resolution: after one pass (the buffers
    // grow to the longest motion), nothing more.
    for (const MotionCheck mode : {MotionCheck::Certified, MotionCheck::Sampled})
    {
        const RobotMotionValidator validator(ctx->si.get(), ctx->checker, mode);
        const auto pass = [&]()
        {
            long validMotions = 0;
            for (std::size_t i = 0; i + 1 < states.size(); ++i)
                validMotions += validator.checkMotion(states[i].get(), states[i + 1].get()) ? 1 : 0;
            return validMotions;
        };
        pass();
        const std::uint64_t exactBefore = ctx->checker->counters().exactClearances;
        countingAllocations = true;
        allocationCount = 0;
        const long validMotions = pass();
        countingAllocations = false;
        // The one exception: FCL's distance, the last resort of a certificate near contact, allocates
        // inside FCL (about a dozen per call: its GJK); everything of ours allocates nothing.
        const std::uint64_t exact = ctx->checker->counters().exactClearances - exactBefore;
        INFO("exact clearances " << exact);
        if (allocationCounting)
            CHECK(allocationCount <= 16 * static_cast<long>(exact));
        CHECK(validMotions > 10);
        CHECK(validMotions < 290);
    }
}

TEST_CASE("Panda checks: FCL's narrow-phase allocations per check stay bounded",
          "[scene][checker][allocation]")
{
    const std::string panda = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda";
    for (const std::string urdf : {"panda.urdf", "panda_mesh.urdf"})
    {
        PackageResolver packages;
        packages.addPackage("panda", panda);
        const auto robot = RobotModel::load(panda + "/" + urdf, panda + "/panda.srdf", packages);
        MotionPlanRequest request;
        request.groupName = "panda_arm";
        const auto ctx = ProblemContext::build(robot, parsePlanningScene(shelfScene, "shelf"), "shelf",
                                               request, "request", "", packages);
        const auto states = spreadStates(*ctx, 200);
        long valid = 0;
        const long allocations = allocationsOfChecks(*ctx, states, valid);
        INFO(urdf << ": " << allocations << " allocations in 200 checks");
        // All inside FCL (GJK objects, box-box contacts); a leak of ours would scale with bodies x checks.
        CHECK(allocations < 20 * 200);
        CHECK(valid > 0);
        CHECK(valid < 200);
    }
}
