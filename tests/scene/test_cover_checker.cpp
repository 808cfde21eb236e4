// The cover checker against plain FCL: the same verdict for every state (random and near-contact states,
// every obstacle kind, padded and not, primitive and meshed robots), motions checked at the resolution agree
// with OMPL's DiscreteMotionValidator, certified motions are valid at every state, the counters add up, and
// threads and repeated runs give the same answers. The 10^6-state version is tool_validity_diff
// (docs/scene.md).

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>
#include <ompl_mgs/scene/SceneYaml.h>
#include <ompl_mgs/scene/ValidityComparison.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <thread>

#include "scene/TinyArm.h"
#include "support/SceneTestSupport.h"
#include "support/ScratchFolder.h"

using namespace ompl_mgs;
using namespace ompl_mgs::test;
using namespace ompl_mgs_test;

namespace
{
    const ValidityOptions plainFcl{StateCheck::Fcl, MotionCheck::Sampled};

    Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, y, z);
        pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return pose;
    }

    /// Every obstacle kind around the tiny arm: boxes, a sphere, a cylinder, a cone, an inline mesh and a
    /// mesh file.
    PlanningScene mixedScene()
    {
        PlanningScene scene;
        scene.objects.push_back(boxObject("block", Eigen::Vector3d(0.3, 0.2, 0.3), at(0.7, 0.5, 0.11, 0.4)));
        scene.objects.push_back(boxObject("slab", Eigen::Vector3d(0.05, 0.8, 0.4), at(-0.6, 0.0, 0.1)));
        SceneObject round;
        round.id = "round";
        round.primitives = {{SolidPrimitive::Type::Sphere, {0.12}},
                            {SolidPrimitive::Type::Cylinder, {0.4, 0.07}},
                            {SolidPrimitive::Type::Cone, {0.3, 0.1}}};
        round.primitivePoses = {poseOf(at(0.2, -0.8, 0.11)), poseOf(at(-0.5, -0.6, 0.1)),
                                poseOf(at(0.9, -0.3, 0.12, 0.7))};
        scene.objects.push_back(round);
        SceneObject tetra;
        tetra.id = "tetra";
        MeshShape inline_;
        inline_.vertices = {{0, 0, 0}, {0.25, 0, 0}, {0, 0.25, 0}, {0, 0, 0.25}};
        inline_.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        tetra.meshes.push_back(inline_);
        tetra.meshPoses.push_back(poseOf(at(-0.3, 0.7, 0.0)));
        scene.objects.push_back(tetra);
        const std::string folder = ompl_mgs::test::scratchFolder("test_cover_checker");
        std::filesystem::create_directories(folder);
        writeCubeStl(folder + "/cube.stl", 0.08);
        SceneObject cube;
        cube.id = "cube";
        MeshShape file;
        file.resource = folder + "/cube.stl";
        cube.meshes.push_back(file);
        cube.meshPoses.push_back(poseOf(at(0.0, 1.0, 0.12, 0.3)));
        scene.objects.push_back(cube);
        return scene;
    }

    std::shared_ptr<ProblemContext> context(std::shared_ptr<const RobotModel> robot,
                                            const PlanningScene& scene, const std::string& group,
                                            double padding, ValidityOptions validity,
                                            const PackageResolver& packages = PackageResolver())
    {
        MotionPlanRequest request;
        request.groupName = group;
        return ProblemContext::build(std::move(robot), scene, "scene.yaml", request, "request.yaml", "",
                                     packages, ProblemFiles().motionResolution, padding, validity);
    }

    void requireAgreement(const ComparisonResult& r, std::size_t expectedStates)
    {
        std::string examples;
        for (const std::string& e : r.examples)
            examples += e + "\n";
        INFO(examples);
        CHECK(r.states == expectedStates);
        CHECK(r.disagreements == 0);
        // FCL's answers within its own tolerance are listed apart; with the same argument order as FCL's
        // broadphase there are none on these seeds either.
        CHECK(r.toleranceDisagreements == 0);
        CHECK(r.motionDisagreements == 0);
        CHECK(r.certifiedButInvalid == 0);
        // Both answers occur, and the near-contact states sit on both sides of the boundary.
        CHECK(r.referenceValid > r.states / 10);
        CHECK(r.referenceValid < r.states - r.states / 10);
        CHECK(r.referenceValidMotions > 0);
        CHECK(r.certifiedValid > 0);
    }

    /// Every state of the straight motion a -> b at factor times the resolution is valid for checker's
    /// problem (the failing state's reason in the message).
    void requireValidAlong(const ProblemContext& checker, const ompl::base::ScopedState<>& a,
                           const ompl::base::ScopedState<>& b, unsigned factor)
    {
        const auto& space = checker.space;
        ompl::base::ScopedState<> probe(space);
        const unsigned steps = factor * space->validSegmentCount(a.get(), b.get());
        for (unsigned i = 0; i <= steps; ++i)
        {
            space->interpolate(a.get(), b.get(), static_cast<double>(i) / steps, probe.get());
            if (!checker.checker->isValid(probe.get()))
            {
                std::string motion;
                for (const double v : a.reals())
                    motion += std::to_string(v) + " ";
                motion += "-> ";
                for (const double v : b.reals())
                    motion += std::to_string(v) + " ";
                INFO(motion << " at " << i << "/" << steps << ": "
                            << checker.checker->explainInvalid(probe.get()).value_or(""));
                REQUIRE(checker.checker->isValid(probe.get()));
            }
        }
    }

    struct Recheck
    {
        int certified{0}, rejected{0};
    };

    /// Draws motions with sample(a, b, draw) (draw counts from 1) until 300 have both ends valid for
    /// reference (or 100000 draws); every one covers certifies is re-checked by reference at a tenth of the
    /// resolution (requireValidAlong).
    template <class Sample>
    Recheck recheckCertifiedMotions(const ProblemContext& reference, const ProblemContext& covers,
                                    Sample sample)
    {
        ompl::base::ScopedState<> a(covers.space), b(covers.space);
        Recheck r;
        for (int draw = 1; r.certified + r.rejected < 300 && draw < 100000; ++draw)
        {
            sample(a, b, draw);
            if (!reference.checker->isValid(a.get()) || !reference.checker->isValid(b.get()))
                continue;
            if (!covers.si->checkMotion(a.get(), b.get()))
            {
                ++r.rejected;
                continue;
            }
            ++r.certified;
            requireValidAlong(reference, a, b, 10);
        }
        return r;
    }

    std::shared_ptr<const RobotModel> panda(const std::string& urdf)
    {
        PackageResolver packages;
        packages.addPackage("panda", std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda");
        const std::string folder = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda/";
        return RobotModel::load(folder + urdf, folder + "panda.srdf", packages);
    }
}  // namespace

TEST_CASE("Covers give FCL's verdicts on the tiny arm among every obstacle kind, padded or not",
          "[scene][covers]")
{
    const PlanningScene scene = mixedScene();
    for (const double padding : {0.0, 0.02})
    {
        CAPTURE(padding);
        const auto reference = context(tinyArm(), scene, "arm", padding, plainFcl);
        const auto covers = context(tinyArm(), scene, "arm", padding, {});
        ComparisonSettings settings;
        settings.randomStates = 3000;
        settings.nearStates = 3000;
        settings.motions = 300;
        settings.maxMotion = 1.0;
        requireAgreement(compareValidity(*reference, *covers, settings), 6000);
    }
}

TEST_CASE(
    "Covers give FCL's verdicts on the Panda (capsules and meshes) and the Ridgeback in scenario scenes",
    "[scene][covers]")
{
    const std::string scenarios = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/scenarios/";
    PackageResolver packages;
    packages.addPackage("panda", std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda");
    const std::string mobile = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/ridgeback_ur10e/";
    const auto ridgeback =
        RobotModel::load(mobile + "ridgeback_ur10e.urdf", mobile + "ridgeback_ur10e.srdf", packages);
    struct Case
    {
        std::shared_ptr<const RobotModel> robot;
        std::string group, scene;
        double padding;
    };
    const auto meshed = panda("panda_mesh.urdf");
    const std::vector<Case> cases{{panda("panda.urdf"), "panda_arm", "panda_shelf/scene0001.yaml", 0.0},
                                  {meshed, "panda_arm", "panda_cage/scene0001.yaml", 0.0},
                                  {meshed, "panda_arm", "panda_bin/scene0001.yaml", 0.01},
                                  {ridgeback, "mobile_manipulator", "mm_table/scene0001.yaml", 0.0}};
    for (const Case& c : cases)
    {
        CAPTURE(c.scene, c.padding);
        const PlanningScene scene = readPlanningScene(scenarios + c.scene);
        const auto reference = context(c.robot, scene, c.group, c.padding, plainFcl, packages);
        const auto covers = context(c.robot, scene, c.group, c.padding, {}, packages);
        ComparisonSettings settings;
        settings.randomStates = 800;
        settings.nearStates = 800;
        settings.motions = 60;
        requireAgreement(compareValidity(*reference, *covers, settings), 1600);
    }
}

TEST_CASE("A certified motion is valid at every state, 100 times finer than the resolution",
          "[scene][covers]")
{
    // Short motions, and long ones that fold and unfold the arm (its tip is farthest from joint1 in the
    // middle of such a motion: the local motion bound must not take it from the ends alone).
    const double range = GENERATE(1.2, 5.0);
    CAPTURE(range);
    const PlanningScene scene = mixedScene();
    const auto covers = context(tinyArm(), scene, "arm", 0.0, {});
    const auto& space = covers->space;
    std::mt19937 engine(7);
    ompl::base::ScopedState<> a(space), b(space);
    int certified = 0, rejected = 0;
    for (int m = 0; m < 300; ++m)
    {
        for (int k = 0; k < 3; ++k)
        {
            a[k] = -2.5 + 5.0 * uniformUnit(engine);
            b[k] = std::clamp(a[k] + range * (uniformUnit(engine) - 0.5), -2.8, 2.8);
        }
        if (!covers->checker->isValid(a.get()))
            continue;
        if (!covers->si->checkMotion(a.get(), b.get()))
        {
            ++rejected;
            continue;
        }
        ++certified;
        requireValidAlong(*covers, a, b, 100);
    }
    CHECK(certified > (range < 2.0 ? 50 : 20));
    CHECK(rejected > 20);
}

TEST_CASE("Long certified motions of the meshed Panda are valid at every tenth of the resolution",
          "[scene][covers]")
{
    // Long motions make the certificate refine clearances far (most of the covers' sphere pairs, where
    // selfClearance and worldClearance prune by branch and bound); a clearance above the truth shows up
    // here as a certified motion through a contact. Plain FCL re-checks every certified motion.
    const std::string scenarios = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/scenarios/";
    PackageResolver packages;
    packages.addPackage("panda", std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda");
    const PlanningScene scene = readPlanningScene(scenarios + "panda_cage/scene0016.yaml");
    const auto meshed = panda("panda_mesh.urdf");
    const auto reference = context(meshed, scene, "panda_arm", 0.0, plainFcl, packages);
    const auto covers = context(meshed, scene, "panda_arm", 0.0, {}, packages);
    const auto& bounds = covers->space->as<ompl::base::RealVectorStateSpace>()->getBounds();
    std::mt19937 engine(11);
    const Recheck r = recheckCertifiedMotions(
        *reference, *covers,
        [&](ompl::base::ScopedState<>& a, ompl::base::ScopedState<>& b, int)
        {
            for (std::size_t k = 0; k < 7; ++k)
            {
                const double lo = bounds.low[k], hi = bounds.high[k];
                a[k] = lo + (hi - lo) * uniformUnit(engine);
                // Inside the limits: an interpolated end may round past a limit it sits on.
                b[k] = std::clamp(a[k] + 3.0 * (uniformUnit(engine) - 0.5), lo + 1e-6, hi - 1e-6);
            }
        });
    CHECK(r.certified > 150);
    CHECK(r.rejected > 15);
}

TEST_CASE(
    "Long certified motions of the padded Ridgeback + UR10e through a passage are valid at every tenth "
    "of the resolution",
    "[scene][covers]")
{
    // The chassis (a box) beside the walls and under the beam, the arm's capsules beside the chassis: the
    // exact clearances are the closed-form box distances (BoxDistance.h). One above the truth shows up here
    // as a certified motion through a contact; plain FCL (with the same padding) re-checks every one.
    const std::string scenarios = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/scenarios/";
    const std::string mobile = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/ridgeback_ur10e/";
    const auto ridgeback = RobotModel::load(mobile + "ridgeback_ur10e.urdf", mobile + "ridgeback_ur10e.srdf");
    const PlanningScene scene = readPlanningScene(scenarios + "mm_passage/scene0004.yaml");
    const auto reference = context(ridgeback, scene, "mobile_manipulator", 0.01, plainFcl);
    const auto covers = context(ridgeback, scene, "mobile_manipulator", 0.01, {});
    const auto& space = covers->space;
    REQUIRE(space->getDimension() == 9);
    std::mt19937 engine(5);
    const auto uniform = [&](double lo, double hi)
    {
        return lo + (hi - lo) * uniformUnit(engine);
    };
    const Recheck r = recheckCertifiedMotions(
        *reference, *covers,
        [&](ompl::base::ScopedState<>& a, ompl::base::ScopedState<>& b, int draw)
        {
            // Base x, y (metres) and heading: beside the wall (x from -0.26 to 0.18, with a passage for y
            // from -1 to 0.2) and moving along it, or through the passage; the arm's joints anywhere.
            const bool along = draw % 2 == 0;
            a[0] = along ? (draw % 4 == 0 ? 1.0 : -1.0) * uniform(0.45, 0.9) : uniform(-1.2, 1.2);
            a[1] = along ? uniform(-2.5, 2.0) : uniform(-1.4, 0.7);
            a[2] = uniform(-M_PI, M_PI);
            for (std::size_t k = 3; k < 9; ++k)
                a[k] = uniform(-M_PI, M_PI);
            b[0] = a[0] + (along ? uniform(-0.2, 0.2) : uniform(-0.8, 0.8));
            b[1] = a[1] + uniform(-0.8, 0.8);
            b[2] = a[2] + uniform(-1.5, 1.5);
            for (std::size_t k = 3; k < 9; ++k)
                b[k] = a[k] + uniform(-1.5, 1.5);
            space->enforceBounds(a.get());
            space->enforceBounds(b.get());
        });
    CAPTURE(r.certified, r.rejected);
    CHECK(r.certified > 60);
    CHECK(r.rejected > 20);
    CHECK(covers->checker->counters().exactClearances > 1000);  // the certificates went down to them
}

TEST_CASE(
    "Long certified arm motions of the Ridgeback + UR10e over its chassis are valid at every tenth of "
    "the resolution",
    "[scene][covers]")
{
    // No obstacles: only the self pairs count, the arm's capsules against the chassis (a box) among them,
    // whose exact distance is segmentBoxDistance.
    const std::string mobile = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/ridgeback_ur10e/";
    const auto ridgeback = RobotModel::load(mobile + "ridgeback_ur10e.urdf", mobile + "ridgeback_ur10e.srdf");
    const auto reference = context(ridgeback, PlanningScene(), "mobile_manipulator", 0.0, plainFcl);
    const auto covers = context(ridgeback, PlanningScene(), "mobile_manipulator", 0.0, {});
    const auto& space = covers->space;
    std::mt19937 engine(9);
    const auto uniform = [&](double lo, double hi)
    {
        return lo + (hi - lo) * uniformUnit(engine);
    };
    const Recheck r =
        recheckCertifiedMotions(*reference, *covers,
                                [&](ompl::base::ScopedState<>& a, ompl::base::ScopedState<>& b, int)
                                {
                                    for (std::size_t k = 0; k < 3; ++k)
                                        b[k] = a[k] = uniform(-1.0, 1.0);
                                    for (std::size_t k = 3; k < 9; ++k)
                                    {
                                        a[k] = uniform(-M_PI, M_PI);
                                        b[k] = a[k] + uniform(-3.0, 3.0);
                                    }
                                    // The upper arm lowered towards the chassis (shoulder lift from level to
                                    // about 70 degrees down).
                                    a[4] = uniform(-0.2, 1.2);
                                    b[4] = a[4] + uniform(-0.4, 0.4);
                                    space->enforceBounds(b.get());
                                });
    CAPTURE(r.certified, r.rejected);
    CHECK(r.certified > 60);
    CHECK(r.rejected > 20);
}

TEST_CASE("A motion from where the last one ended gives the answer of checking it afresh", "[scene][covers]")
{
    // The motion validator reuses the last two ends it checked in full. A chain of motions (each from the
    // previous end, some repeated) on one problem; the same motions on a second one, each after two
    // unrelated motions, so that nothing is reused there.
    const PlanningScene scene = mixedScene();
    const auto chained = context(tinyArm(), scene, "arm", 0.0, {});
    const auto fresh = context(tinyArm(), scene, "arm", 0.0, {});
    const auto& space = chained->space;
    std::mt19937 engine(5);
    ompl::base::ScopedState<> a(space), b(space), other(space), probe(space), stop(space);
    for (int k = 0; k < 3; ++k)
        a[k] = 0.3 * k;
    int valid = 0, invalid = 0;
    std::uint64_t chainedStates = 0, freshStates = 0;  // in the motions compared
    const auto states = [](const ProblemContext& c)
    {
        return c.checker->counters().motionStates;
    };
    for (int m = 0; m < 200; ++m)
    {
        for (int k = 0; k < 3; ++k)
            b[k] = std::clamp(a[k] + 0.8 * (uniformUnit(engine) - 0.5), -2.8, 2.8);
        for (int k = 0; k < 3; ++k)
            other[k] = -2.5 + 5.0 * uniformUnit(engine);
        std::pair<ompl::base::State*, double> last{stop.get(), 0.0}, lastFresh{stop.get(), 0.0};
        // Two unrelated motions (neither end is a or b) push a and b out of fresh's reused ends.
        const auto unrelated = [&]()
        {
            fresh->si->checkMotion(other.get(), probe.get());
            fresh->si->checkMotion(probe.get(), other.get());
        };
        for (int k = 0; k < 3; ++k)
            probe[k] = -2.5 + 5.0 * uniformUnit(engine);
        unrelated();
        std::uint64_t before = states(*fresh);
        const bool expected = fresh->si->checkMotion(a.get(), b.get());
        freshStates += states(*fresh) - before;
        unrelated();
        before = states(*fresh);
        const bool expectedLast = fresh->si->getMotionValidator()->checkMotion(a.get(), b.get(), lastFresh);
        freshStates += states(*fresh) - before;

        before = states(*chained);
        REQUIRE(chained->si->checkMotion(a.get(), b.get()) == expected);
        REQUIRE(chained->si->getMotionValidator()->checkMotion(a.get(), b.get(), last) == expectedLast);
        chainedStates += states(*chained) - before;
        if (!expectedLast)
            REQUIRE(last.second == lastFresh.second);
        REQUIRE(chained->si->checkMotion(a.get(), b.get()) == expected);  // both ends reused
        ++(expected ? valid : invalid);
        if (expected)
            a = b;  // the next motion starts where this one ended
    }
    CHECK(valid > 40);
    CHECK(invalid > 20);
    // Reuse shows in the states looked at: at least one end per step (the start, from the step before).
    CHECK(chainedStates + 200 <= freshStates);
}

TEST_CASE("Sampled motions agree with OMPL's DiscreteMotionValidator, also with lastValid", "[scene][covers]")
{
    const PlanningScene scene = mixedScene();
    const auto reference = context(tinyArm(), scene, "arm", 0.0, plainFcl);
    const auto covers = context(tinyArm(), scene, "arm", 0.0, {StateCheck::Covers, MotionCheck::Sampled});
    const auto& space = covers->space;
    std::mt19937 engine(11);
    ompl::base::ScopedState<> a(space), b(space), last(space), expectedLast(space);
    int valid = 0, invalid = 0;
    for (int m = 0; m < 300; ++m)
    {
        for (int k = 0; k < 3; ++k)
        {
            a[k] = -2.5 + 5.0 * uniformUnit(engine);
            b[k] = a[k] + 1.5 * (uniformUnit(engine) - 0.5);
        }
        if (!reference->checker->isValid(a.get()))
            continue;
        const bool expected = reference->si->checkMotion(a.get(), b.get());
        REQUIRE(covers->si->checkMotion(a.get(), b.get()) == expected);
        std::pair<ompl::base::State*, double> got(last.get(), 0.0), want(expectedLast.get(), 0.0);
        REQUIRE(covers->si->getMotionValidator()->checkMotion(a.get(), b.get(), got) == expected);
        REQUIRE(reference->si->getMotionValidator()->checkMotion(a.get(), b.get(), want) == expected);
        if (!expected)
        {
            REQUIRE(got.second == want.second);
            REQUIRE(space->distance(last.get(), expectedLast.get()) == 0.0);
        }
        ++(expected ? valid : invalid);
    }
    CHECK(valid > 30);
    CHECK(invalid > 30);
}

TEST_CASE("Counters: every state check is decided by one level, motions are counted", "[scene][covers]")
{
    const auto meshed = panda("panda_mesh.urdf");
    const PlanningScene scene =
        readPlanningScene(std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/micro/panda_shelf.yaml");
    PackageResolver packages;
    const auto covers = context(meshed, scene, "panda_arm", 0.0, {}, packages);
    std::mt19937 engine(3);
    std::vector<ompl::base::ScopedState<>> states;
    for (int i = 0; i < 400; ++i)
    {
        ompl::base::ScopedState<> s(covers->space);
        for (std::size_t k = 0; k < covers->group.variables.size(); ++k)
        {
            const auto v = static_cast<std::size_t>(covers->group.variables[k]);
            s[k] = meshed->variableLower(v) +
                   (meshed->variableUpper(v) - meshed->variableLower(v)) * uniformUnit(engine);
        }
        states.push_back(s);
    }
    covers->checker->resetCounters();
    std::size_t invalid = 0;
    for (const auto& s : states)
        invalid += covers->checker->isValid(s.get()) ? 0 : 1;
    CheckerCounters c = covers->checker->counters();
    CHECK(c.states == states.size());
    CHECK(c.invalidStates == invalid);
    CHECK(c.byLimits + c.byStatic + c.coverFree + c.coverContact + c.byFcl == c.states);
    CHECK(c.coverFree > c.states / 2);
    CHECK(c.coverContact > 0);
    CHECK(c.byFcl < c.states / 10);
    std::size_t motions = 0;
    for (std::size_t i = 0; i + 1 < states.size(); ++i)
        if (covers->checker->isValid(states[i].get()))
        {
            covers->si->checkMotion(states[i].get(), states[i + 1].get());
            ++motions;
        }
    c = covers->checker->counters();
    CHECK(c.motions == motions);
    CHECK(c.invalidMotions > 0);
    CHECK(c.motionStates >= 2 * motions);
    CHECK(c.certifiedSegments > 0);
    covers->checker->resetCounters();
    CHECK(covers->checker->counters().states == 0);
    CHECK(covers->checker->counters().motions == 0);
}

TEST_CASE("Motion checks from several threads give the sequential answers", "[scene][covers][threads]")
{
    const PlanningScene scene = mixedScene();
    const auto covers = context(tinyArm(), scene, "arm", 0.01, {});
    const auto& space = covers->space;
    std::mt19937 engine(5);
    std::vector<std::pair<ompl::base::ScopedState<>, ompl::base::ScopedState<>>> motions;
    while (motions.size() < 200)
    {
        ompl::base::ScopedState<> a(space), b(space);
        for (int k = 0; k < 3; ++k)
        {
            a[k] = -2.5 + 5.0 * uniformUnit(engine);
            b[k] = a[k] + 1.0 * (uniformUnit(engine) - 0.5);
        }
        if (covers->checker->isValid(a.get()))
            motions.emplace_back(a, b);
    }
    std::vector<char> expected;
    for (const auto& [a, b] : motions)
        expected.push_back(covers->si->checkMotion(a.get(), b.get()) ? 1 : 0);
    std::vector<std::vector<char>> got(4, std::vector<char>(motions.size()));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]()
            {
                for (int round = 0; round < 3; ++round)
                    for (std::size_t i = 0; i < motions.size(); ++i)
                    {
                        const std::size_t m = (i + 37 * t) % motions.size();
                        got[t][m] =
                            covers->si->checkMotion(motions[m].first.get(), motions[m].second.get()) ? 1 : 0;
                    }
            });
    for (std::thread& thread : threads)
        thread.join();
    for (int t = 0; t < 4; ++t)
        CHECK(got[t] == expected);
}

TEST_CASE("The same inputs give the same comparison, bit for bit", "[scene][covers]")
{
    const PlanningScene scene = mixedScene();
    const auto reference = context(tinyArm(), scene, "arm", 0.0, plainFcl);
    const auto covers = context(tinyArm(), scene, "arm", 0.0, {});
    ComparisonSettings settings;
    settings.randomStates = 300;
    settings.nearStates = 300;
    settings.motions = 50;
    const ComparisonResult first = compareValidity(*reference, *covers, settings);
    const ComparisonResult second = compareValidity(*reference, *covers, settings);
    CHECK(first.referenceValid == second.referenceValid);
    CHECK(first.referenceValidMotions == second.referenceValidMotions);
    CHECK(first.certifiedValid == second.certifiedValid);
}

TEST_CASE("Checking modes are named in flags and InputErrors", "[scene][covers][errors]")
{
    CHECK(parseStateCheck("covers", "--checker") == StateCheck::Covers);
    CHECK(parseStateCheck("fcl", "--checker") == StateCheck::Fcl);
    CHECK(parseMotionCheck("certified", "--motion-check") == MotionCheck::Certified);
    CHECK(parseMotionCheck("sampled", "--motion-check") == MotionCheck::Sampled);
    CHECK(toString(StateCheck::Fcl) == "fcl");
    CHECK(toString(MotionCheck::Certified) == "certified");
    try
    {
        parseStateCheck("vamp", "--checker");
        FAIL("no error");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "--checker");
        CHECK(e.problem() == "unknown state check 'vamp' (covers or fcl)");
    }
    // Plain FCL keeps OMPL's own motion validator; the default is the certified one.
    const auto plain = context(tinyArm(), PlanningScene(), "arm", 0.0, plainFcl);
    CHECK_FALSE(plain->motionValidator);
    CHECK(std::dynamic_pointer_cast<ompl::base::DiscreteMotionValidator>(plain->si->getMotionValidator()));
    const auto fresh = context(tinyArm(), PlanningScene(), "arm", 0.0, {});
    REQUIRE(fresh->motionValidator);
    CHECK(fresh->motionValidator->mode() == MotionCheck::Certified);
    CHECK(fresh->checker->stateCheck() == StateCheck::Covers);
}
