// Link padding of the validity checker: the links the group moves grow by the padding against the world;
// static links and self-collision keep the real shapes. Hand-made robots whose distances are known exactly.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "scene/TinyArm.h"
#include "support/InputErrorOf.h"
#include "support/SceneTestSupport.h"
#include "support/ScratchFolder.h"

using namespace ompl_mgs;
using namespace ompl_mgs::test;  // support/: scene objects, InputError helpers
using namespace ompl_mgs_test;   // the tiny arm

namespace
{
    Eigen::Isometry3d at(double x, double y, double z)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, y, z);
        return pose;
    }

    /// A probe robot: a static base box and link1 on a prismatic joint along x at (0.5, 0, 0.5), carrying
    /// one shape (URDF geometry text) at its origin. baseGeometry replaces the base box when not empty.
    std::shared_ptr<const RobotModel> probeRobot(const std::string& linkGeometry,
                                                 const std::string& baseGeometry = "",
                                                 const std::string& baseDir = ".")
    {
        const std::string base = baseGeometry.empty() ? R"(<box size="0.2 0.2 0.1"/>)" : baseGeometry;
        const std::string urdf = R"(<?xml version="1.0"?>
<robot name="probe">
  <link name="base_link"><collision><geometry>)" +
                                 base +
                                 R"(</geometry></collision></link>
  <link name="link1"><collision><geometry>)" +
                                 linkGeometry +
                                 R"(</geometry></collision></link>
  <joint name="joint1" type="prismatic">
    <parent link="base_link"/><child link="link1"/><origin xyz="0.5 0 0.5"/><axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="1" velocity="1"/>
  </joint>
</robot>
)";
        const std::string srdf = R"(<?xml version="1.0"?>
<robot name="probe"><group name="probe"><joint name="joint1"/></group></robot>
)";
        return RobotModel::fromStrings(urdf, srdf, PackageResolver(), baseDir);
    }

    std::shared_ptr<ProblemContext> probeContext(std::shared_ptr<const RobotModel> robot,
                                                 const PlanningScene& scene, double padding)
    {
        MotionPlanRequest request;
        request.groupName = "probe";
        return ProblemContext::build(std::move(robot), scene, "scene.yaml", request, "request.yaml", "",
                                     PackageResolver(), ProblemFiles().motionResolution, padding);
    }

    /// A 0.1 m cube STL (centred at the origin) in the test build folder; returns the folder.
    std::string cubeStlFolder()
    {
        const std::string folder = ompl_mgs::test::scratchFolder("test_padding_meshes");
        std::filesystem::create_directories(folder);
        ompl_mgs::test::writeCubeStl(folder + "/cube.stl", 0.05);
        return folder;
    }
}  // namespace

TEST_CASE("A link 5 mm from a box is valid without padding and invalid with 1 cm", "[scene][padding]")
{
    const std::vector<double> q{0.3, -0.5, 0.7};
    const auto robot = tinyArm();
    PlanningScene scene;
    // A 0.1 m cube aligned with link3, its near face 5 mm beyond link3's far face.
    scene.objects.push_back(boxObject("probe_box", Eigen::Vector3d(0.1, 0.1, 0.1),
                                      link3Tip(*robot, q) * Eigen::Translation3d(0.05 + 0.005, 0, 0)));

    const auto plain = tinyArmContext(scene, armRequest("arm", q), 0.0);
    CHECK(plain->checker->padding() == 0.0);
    CHECK(plain->checker->isValid(plain->start.get()));
    CHECK_FALSE(plain->checker->explainInvalid(plain->start.get()));
    CHECK(plain->checker->clearance(plain->start.get()) == Approx(0.005).margin(1e-6));

    const auto padded = tinyArmContext(scene, armRequest("arm", q), 0.01);
    CHECK(padded->padding == 0.01);
    CHECK(padded->checker->padding() == 0.01);
    CHECK_FALSE(padded->checker->isValid(padded->start.get()));
    CHECK(padded->checker->explainInvalid(padded->start.get()).value_or("") == "link3 <-> probe_box");
    CHECK(padded->checker->clearance(padded->start.get()) <= 0.0);

    // 3 mm of padding leaves 2 mm: the clearance is that of the grown link.
    const auto thin = tinyArmContext(scene, armRequest("arm", q), 0.003);
    CHECK(thin->checker->isValid(thin->start.get()));
    CHECK(thin->checker->clearance(thin->start.get()) == Approx(0.002).margin(1e-6));

    // The motion check of the planning space sees the padding too (the same checker).
    CHECK_FALSE(padded->si->isValid(padded->start.get()));
}

TEST_CASE("Each primitive grows by the padding in every direction", "[scene][padding]")
{
    // Extents of each shape from link1's origin at (0.5, 0, 0.5): along x (side) and along z (FCL's
    // cylinder and capsule axis). A wall faces +x, a ceiling faces +z, each `gap` away.
    struct Case
    {
        std::string geometry;
        double xExtent;
        double zExtent;
    };
    const Case cases[] = {{R"(<box size="0.1 0.1 0.1"/>)", 0.05, 0.05},
                          {R"(<sphere radius="0.05"/>)", 0.05, 0.05},
                          {R"(<cylinder radius="0.05" length="0.2"/>)", 0.05, 0.1},
                          {R"(<capsule radius="0.05" length="0.2"/>)", 0.05, 0.15}};
    const double gap = 0.02;
    for (const Case& c : cases)
        for (const bool wall : {true, false})
        {
            CAPTURE(c.geometry, wall);
            PlanningScene scene;
            if (wall)
                scene.objects.push_back(boxObject("wall", Eigen::Vector3d(0.1, 0.4, 0.4),
                                                  at(0.5 + c.xExtent + gap + 0.05, 0.0, 0.5)));
            else
                scene.objects.push_back(boxObject("ceiling", Eigen::Vector3d(0.4, 0.4, 0.1),
                                                  at(0.5, 0.0, 0.5 + c.zExtent + gap + 0.05)));
            const auto robot = probeRobot(c.geometry);
            const auto plain = probeContext(robot, scene, 0.0);
            CHECK(plain->checker->clearance(plain->start.get()) == Approx(gap).margin(1e-4));
            for (const double padding : {0.005, 0.019, 0.021})
            {
                CAPTURE(padding);
                const auto ctx = probeContext(robot, scene, padding);
                CHECK(ctx->checker->isValid(ctx->start.get()) == (padding < gap));
                if (padding < gap)
                    CHECK(ctx->checker->clearance(ctx->start.get()) == Approx(gap - padding).margin(1e-4));
                else
                    CHECK(ctx->checker->explainInvalid(ctx->start.get()).value_or("") ==
                          (wall ? "link1 <-> wall" : "link1 <-> ceiling"));
            }
        }
}

TEST_CASE("Links the group does not move keep their real shape against the world", "[scene][padding]")
{
    // A table 1 mm under the base box (z = -0.05): the base stays valid with 1 cm of padding.
    PlanningScene scene;
    scene.objects.push_back(boxObject("table", Eigen::Vector3d(1.0, 1.0, 0.1), at(0.0, 0.0, -0.101)));
    // A block 5 mm beside link1 (y = -0.05 at zero), which group "arm" moves and group "elbow" holds.
    scene.objects.push_back(boxObject("block", Eigen::Vector3d(0.1, 0.1, 0.1), at(0.25, -0.105, 0.11)));
    const std::vector<double> zero{0.0, 0.0, 0.0};
    for (const double padding : {0.0, 0.01})
    {
        CAPTURE(padding);
        const auto elbow = tinyArmContext(scene, armRequest("elbow", zero), padding);
        CHECK(elbow->checker->isValid(groupState(*elbow, {0.0, 0.0}).get()));
        CHECK(elbow->checker->isValid(groupState(*elbow, {1.0, -1.0}).get()));
        const auto arm = tinyArmContext(scene, armRequest("arm", zero), padding);
        // The base stands on the table whatever the padding; link1 is padded once the group moves it.
        const auto state = groupState(*arm, {0.0, 0.0, 0.0});
        CHECK(arm->checker->isValid(state.get()) == (padding == 0.0));
        if (padding > 0.0)
            CHECK(arm->checker->explainInvalid(state.get()).value_or("") == "link1 <-> block");
        // Turned away from the block, only the base is near an obstacle.
        CHECK(arm->checker->isValid(groupState(*arm, {M_PI / 2, 0.0, 0.0}).get()));
    }
    // The base would collide if it were padded: the table is 1 mm away. Its clearance counts the real base.
    const auto arm = tinyArmContext(scene, armRequest("arm", {M_PI / 2, 0.0, 0.0}), 0.01);
    CHECK(arm->checker->clearance(arm->start.get()) == Approx(0.001).margin(1e-6));
}

TEST_CASE("Padding leaves self-collision unchanged", "[scene][padding]")
{
    // With the elbow folded (joint2 = 2.8), sweep joint3 in 0.002 rad steps (under 1 mm of link3 travel
    // near link1) across the edge of self-collision: padded self-collision would move the edge by many
    // steps.
    const auto plain = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}), 0.0);
    const auto padded = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}), 0.01);
    int valid = 0;
    int invalid = 0;
    for (int i = 0; i <= 2900; ++i)
    {
        const double q3 = -2.9 + 0.002 * i;
        const auto a = groupState(*plain, {0.0, 2.8, q3});
        const auto b = groupState(*padded, {0.0, 2.8, q3});
        const bool isValid = plain->checker->isValid(a.get());
        REQUIRE(padded->checker->isValid(b.get()) == isValid);
        REQUIRE(padded->checker->explainInvalid(b.get()) == plain->checker->explainInvalid(a.get()));
        ++(isValid ? valid : invalid);
    }
    CHECK(valid > 100);
    CHECK(invalid > 100);
    CHECK(padded->checker->explainInvalid(groupState(*padded, {0.0, 2.8, 2.8}).get()).value_or("") ==
          "link1 <-> link3");
}

TEST_CASE("Zero padding gives the unpadded checker's answers bit for bit", "[scene][padding]")
{
    PlanningScene scene;
    scene.objects.push_back(boxObject("block", Eigen::Vector3d(0.3, 0.3, 0.3), at(0.6, 0.6, 0.11)));
    scene.objects.push_back(boxObject("post", Eigen::Vector3d(0.1, 0.1, 0.4), at(-0.7, 0.3, 0.11)));
    const auto reference =
        ProblemContext::build(tinyArm(), scene, "scene.yaml", armRequest("arm", {0.0, 0.0, 0.0}),
                              "request.yaml", "", PackageResolver());
    const auto zero = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}), 0.0);
    const auto padded = tinyArmContext(scene, armRequest("arm", {0.0, 0.0, 0.0}), 0.02);
    int validZero = 0;
    int validPadded = 0;
    for (int i = 0; i < 400; ++i)
    {
        const std::vector<double> q{-3.0 + 0.015 * i, 2.9 * std::sin(0.37 * i), 2.9 * std::cos(0.11 * i)};
        const auto r = groupState(*reference, q);
        const auto z = groupState(*zero, q);
        const auto p = groupState(*padded, q);
        const bool valid = reference->checker->isValid(r.get());
        REQUIRE(zero->checker->isValid(z.get()) == valid);
        REQUIRE(zero->checker->explainInvalid(z.get()) == reference->checker->explainInvalid(r.get()));
        const double c = reference->checker->clearance(r.get());
        REQUIRE(zero->checker->clearance(z.get()) == c);
        // Padding only removes states, and the padded clearance is never larger (penetration depths of
        // FCL's signed distance are not comparable: only their sign is).
        const bool paddedValid = padded->checker->isValid(p.get());
        REQUIRE((!paddedValid || valid));
        const double paddedClearance = padded->checker->clearance(p.get());
        if (c > 0.0)
            REQUIRE(paddedClearance <= c + 1e-9);
        else
            REQUIRE(paddedClearance <= 0.0);
        validZero += valid ? 1 : 0;
        validPadded += paddedValid ? 1 : 0;
    }
    CHECK(validPadded > 50);
    CHECK(validPadded < validZero);
}

TEST_CASE("A padded meshed link keeps the padding from obstacles, with both state checks", "[scene][padding]")
{
    // link1 is a 0.1 m cube mesh at (0.5 + q, 0, 0.5); a box's near face at x = 0.85, so the real gap is
    // 0.3 - q. Padded, the mesh is its cover's fine spheres grown by p: never closer than p, and never
    // rejected beyond p plus the cover's overshoot.
    const std::string folder = cubeStlFolder();
    const std::string mesh = R"(<mesh filename="cube.stl"/>)";
    const auto meshLink = probeRobot(mesh, "", folder);
    PlanningScene scene;
    scene.objects.push_back(boxObject("wall", Eigen::Vector3d(0.2, 0.2, 0.2), at(0.95, 0.0, 0.5)));
    const double p = 0.01;
    const auto covers = probeContext(meshLink, scene, p);
    MotionPlanRequest request;
    request.groupName = "probe";
    const auto fcl =
        ProblemContext::build(meshLink, scene, "scene.yaml", request, "request.yaml", "", PackageResolver(),
                              ProblemFiles().motionResolution, p, {StateCheck::Fcl, MotionCheck::Sampled});
    const double overshoot = meshLink->cover(1, 0).fineOvershoot;
    CHECK(overshoot < 0.03);
    int valid = 0, invalid = 0;
    for (int i = 0; i <= 400; ++i)
    {
        const double q = 0.2 + 0.0005 * i;
        const double gap = 0.3 - q;
        const bool answer = covers->checker->isValid(groupState(*covers, {q}).get());
        REQUIRE(fcl->checker->isValid(groupState(*fcl, {q}).get()) == answer);
        if (gap <= p)
            REQUIRE_FALSE(answer);
        if (gap > p + overshoot + 1e-6)
            REQUIRE(answer);
        ++(answer ? valid : invalid);
    }
    CHECK(valid > 50);
    CHECK(invalid > 50);
    CHECK(covers->checker->explainInvalid(groupState(*covers, {0.3}).get()).value_or("") == "link1 <-> wall");
    // A meshed static base keeps its real shape: 1 mm above a floor it stays valid with padding.
    const auto meshBase = probeRobot(R"(<box size="0.1 0.1 0.1"/>)", mesh, folder);
    PlanningScene floor;
    floor.objects.push_back(boxObject("floor", Eigen::Vector3d(1.0, 1.0, 0.1), at(0.0, 0.0, -0.101)));
    const auto ctx = probeContext(meshBase, floor, 0.01);
    CHECK(ctx->checker->isValid(ctx->start.get()));
}

TEST_CASE("Negative or non-finite padding is an InputError", "[scene][padding][errors]")
{
    for (const double bad :
         {-0.001, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    {
        CAPTURE(bad);
        const auto error = inputErrorThrownBy(
            [&] {
                tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}), bad);
            });
        REQUIRE(error);
        CHECK(error->where() == "padding");
        CHECK(error->problem().find("must be a finite number of metres >= 0") != std::string::npos);
    }
    // The checker's own constructor checks it too.
    const auto ctx = tinyArmContext(PlanningScene(), armRequest("arm", {0.0, 0.0, 0.0}), 0.0);
    const auto own = inputErrorThrownBy(
        [&]
        { RobotValidityChecker(ctx->si, ctx->robot, ctx->group, ctx->world, ctx->startPositions, -0.5); });
    REQUIRE(own);
    CHECK(own->where() == "padding");
}

TEST_CASE("A padded link 1 mm clear of a wall can move away: certified motions near contact",
          "[scene][padding]")
{
    // A box link (its sphere cover sticks out beyond the faces by more than 1 mm) with 1 cm of padding,
    // 1 mm from a wall at +x once grown: the state is valid, the covers' clearance there is at most zero,
    // so only the exact distance (the validator's last resort) certifies a motion away from the wall.
    PlanningScene scene;
    const double face = 0.5 + 0.05 + 0.01 + 0.001;  // link1's centre + half side + padding + 1 mm
    scene.objects.push_back(boxObject("wall", Eigen::Vector3d(0.1, 1.0, 1.0), at(face + 0.05, 0.0, 0.5)));
    const auto context = probeContext(probeRobot(R"(<box size="0.1 0.1 0.1"/>)"), scene, 0.01);
    ompl::base::ScopedState<> nearWall(context->space), away(context->space), into(context->space);
    nearWall[0] = 0.0;
    away[0] = -0.3;
    into[0] = 0.002;  // 1 mm into the wall once grown
    REQUIRE(context->si->isValid(nearWall.get()));
    REQUIRE_FALSE(context->si->isValid(into.get()));
    REQUIRE(context->motionValidator);
    REQUIRE(context->motionValidator->mode() == MotionCheck::Certified);
    context->checker->resetCounters();
    CHECK(context->si->checkMotion(nearWall.get(), away.get()));
    CHECK(context->si->checkMotion(away.get(), nearWall.get()));
    CHECK(context->checker->counters().exactClearances > 0);
    CHECK(context->checker->counters().uncertifiable == 0);
    CHECK_FALSE(context->si->checkMotion(away.get(), into.get()));
}
