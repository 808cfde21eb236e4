// Forward kinematics against hand computations and the published DH tables; Jacobians against finite
// differences of forward kinematics.

#include <ompl/base/ScopedState.h>
#include <ompl_mgs/robot/GroupStateSpace.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <random>

#include "robot/KinematicsReference.h"
#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

// Counts heap allocations while armed, to show that FK and Jacobians do not allocate.
namespace
{
    std::atomic<bool> countAllocations{false};
    std::atomic<long> allocations{0};
}  // namespace

// Every form is replaced, so that memory is always taken and given back by the same pair (malloc/free), also
// under AddressSanitizer.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace
{
    void* countedAllocate(std::size_t size, std::size_t alignment)
    {
        if (countAllocations.load(std::memory_order_relaxed))
            allocations.fetch_add(1, std::memory_order_relaxed);
        if (size == 0)
            size = 1;
        if (alignment <= alignof(std::max_align_t))
            return std::malloc(size);
        return std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    }
    void* countedAllocateOrThrow(std::size_t size, std::size_t alignment)
    {
        if (void* p = countedAllocate(size, alignment))
            return p;
        throw std::bad_alloc();
    }
}  // namespace

void* operator new(std::size_t size)
{
    return countedAllocateOrThrow(size, 0);
}
void* operator new[](std::size_t size)
{
    return countedAllocateOrThrow(size, 0);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    return countedAllocate(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
    return countedAllocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment)
{
    return countedAllocateOrThrow(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment)
{
    return countedAllocateOrThrow(size, static_cast<std::size_t>(alignment));
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept
{
    return countedAllocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept
{
    return countedAllocate(size, static_cast<std::size_t>(alignment));
}
void operator delete(void* p) noexcept
{
    std::free(p);
}
void operator delete[](void* p) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
    std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept
{
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept
{
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept
{
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept
{
    std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept
{
    std::free(p);
}
#pragma GCC diagnostic pop

namespace
{
    std::shared_ptr<const RobotModel> panda()
    {
        return RobotModel::load(robotsDir() + "/panda/panda.urdf", robotsDir() + "/panda/panda.srdf");
    }

    /// Checks J against central differences of FK for a point on a link, at positions q.
    void checkJacobian(const RobotModel& model, std::vector<double> q, std::size_t link,
                       const Eigen::Vector3d& point)
    {
        const std::size_t n = model.variableCount();
        Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
        model.jacobian(q.data(), link, point, J);
        std::vector<Eigen::Isometry3d> plus(model.linkCount()), minus(model.linkCount());
        const double h = 1e-6;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double saved = q[i];
            q[i] = saved + h;
            model.forwardKinematics(q.data(), plus.data());
            q[i] = saved - h;
            model.forwardKinematics(q.data(), minus.data());
            q[i] = saved;
            const Eigen::Vector3d linear = (plus[link] * point - minus[link] * point) / (2 * h);
            const Eigen::AngleAxisd delta(plus[link].linear() * minus[link].linear().transpose());
            const Eigen::Vector3d angular = delta.axis() * delta.angle() / (2 * h);
            INFO("variable " << model.variableNames()[i] << " link " << model.linkName(link));
            CHECK((J.block<3, 1>(0, i) - linear).norm() < 1e-6);
            CHECK((J.block<3, 1>(3, i) - angular).norm() < 1e-6);
        }
    }
}  // namespace

TEST_CASE("Panda FK matches hand computation", "[robot][kinematics]")
{
    const auto model = panda();
    REQUIRE(model->variableCount() == 8);  // 7 arm joints + finger joint 1 (joint 2 mimics it)
    const int flange = model->linkIndex("panda_link8");
    REQUIRE(flange >= 0);
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    std::vector<double> q(8, 0.0);

    // All zeros: flange at (a7, 0, d1 + d3 + d5 - d_flange), pointing down.
    model->forwardKinematics(q.data(), poses.data());
    CHECK((poses[flange].translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm() < 1e-9);
    CHECK((poses[flange].linear() - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm() < 1e-9);
    CHECK(poses[0].isApprox(Eigen::Isometry3d::Identity()));

    // Joint 1 by 90 degrees turns the arm about the vertical axis.
    q[0] = M_PI / 2;
    model->forwardKinematics(q.data(), poses.data());
    CHECK((poses[flange].translation() - Eigen::Vector3d(0, 0.088, 0.926)).norm() < 1e-9);

    // Joint 2 by 90 degrees tips everything above the shoulder (z 0.333) forward: (x, z) -> (z, -x).
    q[0] = 0;
    q[1] = M_PI / 2;
    model->forwardKinematics(q.data(), poses.data());
    CHECK((poses[flange].translation() - Eigen::Vector3d(0.593, 0, 0.333 - 0.088)).norm() < 1e-9);

    // Fingers: finger joint 2 mimics joint 1, both open sideways from the hand.
    std::fill(q.begin(), q.end(), 0.0);
    q[7] = 0.03;
    model->forwardKinematics(q.data(), poses.data());
    const Eigen::Isometry3d hand = poses[model->linkIndex("panda_hand")];
    const Eigen::Vector3d left = hand.inverse() * poses[model->linkIndex("panda_leftfinger")].translation();
    const Eigen::Vector3d right = hand.inverse() * poses[model->linkIndex("panda_rightfinger")].translation();
    CHECK((left - Eigen::Vector3d(0, 0.03, 0.0584)).norm() < 1e-12);
    CHECK((right - Eigen::Vector3d(0, -0.03, 0.0584)).norm() < 1e-12);
}

TEST_CASE("Panda FK matches Franka's published DH table at random configurations", "[robot][kinematics]")
{
    const auto model = panda();
    const int flange = model->linkIndex("panda_link8");
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 50; ++trial)
    {
        const std::vector<double> q = randomPositions(*model, rng);
        model->forwardKinematics(q.data(), poses.data());
        const Eigen::Isometry3d expected = pandaFlangeDh(q.data());
        CHECK((poses[flange].translation() - expected.translation()).norm() < 1e-9);
        CHECK((poses[flange].linear() - expected.linear()).norm() < 1e-9);
    }
}

TEST_CASE("UR10e FK matches the published standard DH parameters", "[robot][kinematics]")
{
    const auto model = RobotModel::load(robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                        robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
    REQUIRE(model->variableCount() == 9);
    const int tool = model->linkIndex("tool0");
    const int mount = model->linkIndex("ur_base_link");
    std::vector<Eigen::Isometry3d> poses(model->linkCount());

    std::vector<double> q(9, 0.0);
    model->forwardKinematics(q.data(), poses.data());
    // Zero pose: tool at (a2 + a3, -(d4 + d6), d1 - d5) in the arm base frame, which sits on the base top.
    const Eigen::Vector3d zeroTool = poses[mount].inverse() * poses[tool].translation();
    CHECK((zeroTool - Eigen::Vector3d(-1.18425, -0.2907, 0.06085)).norm() < 1e-9);
    CHECK((poses[mount].translation() - Eigen::Vector3d(0, 0, 0.296)).norm() < 1e-12);

    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 50; ++trial)
    {
        q = randomPositions(*model, rng);
        model->forwardKinematics(q.data(), poses.data());
        const Eigen::Isometry3d base =
            Eigen::Translation3d(q[0], q[1], 0.296) * Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ());
        const Eigen::Isometry3d expected = base * ur10eToolDh(q.data() + 3);
        CHECK((poses[tool].translation() - expected.translation()).norm() < 1e-9);
        CHECK((poses[tool].linear() - expected.linear()).norm() < 1e-9);
    }
}

TEST_CASE("Jacobians match finite differences of FK", "[robot][kinematics]")
{
    std::mt19937_64 rng(3);
    SECTION("Panda, flange and a point on the fingers (mimic joint)")
    {
        const auto model = panda();
        for (int trial = 0; trial < 5; ++trial)
        {
            const std::vector<double> q = randomPositions(*model, rng);
            checkJacobian(*model, q, model->linkIndex("panda_link8"), Eigen::Vector3d(0.01, -0.02, 0.1));
            checkJacobian(*model, q, model->linkIndex("panda_rightfinger"), Eigen::Vector3d(0, 0, 0.04));
            checkJacobian(*model, q, model->linkIndex("panda_link4"), Eigen::Vector3d::Zero());
        }
    }
    SECTION("Ridgeback + UR10e: prismatic, continuous and revolute joints")
    {
        const auto model = RobotModel::load(robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                            robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
        for (int trial = 0; trial < 5; ++trial)
            checkJacobian(*model, randomPositions(*model, rng), model->linkIndex("tool0"),
                          Eigen::Vector3d(0, 0, 0.15));
    }
}

TEST_CASE("Prismatic, planar and floating joints", "[robot][kinematics]")
{
    const std::string text = urdf(R"(
  <link name="world"/><link name="slider"/><link name="plane"/><link name="free"/><link name="arm"/>
  <joint name="slide" type="prismatic"><parent link="world"/><child link="slider"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="0.3"/></joint>
  <joint name="base" type="planar"><parent link="slider"/><child link="plane"/><axis xyz="0 0 1"/></joint>
  <joint name="float" type="floating"><parent link="plane"/><child link="free"/><origin xyz="0 0 0.5"/></joint>
  <joint name="elbow" type="revolute"><parent link="free"/><child link="arm"/><origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)");
    const auto model = RobotModel::fromStrings(text, "", PackageResolver(), ".");
    REQUIRE(model->variableCount() == 1 + 3 + 7 + 1);
    CHECK(model->variableNames()[1] == "base/x");
    CHECK(model->variableNames()[3] == "base/theta");
    CHECK(model->variableNames()[4] == "float/trans_x");
    CHECK(model->variableNames()[10] == "float/rot_w");
    CHECK(model->variableBounded(0));
    CHECK_FALSE(model->variableBounded(3));  // planar theta
    CHECK_FALSE(model->variableBounded(1));  // planar x without limits
    CHECK(model->maxVelocity(0) == 0.3);

    std::vector<double> q = model->defaultPositions();
    CHECK(q[10] == 1.0);  // identity quaternion
    std::vector<Eigen::Isometry3d> poses(model->linkCount());

    // slide 0.25 along its axis (turned to world y), planar (0.1, 0.2, 90 deg), no float motion.
    q[0] = 0.25;
    q[1] = 0.1;
    q[2] = 0.2;
    q[3] = M_PI / 2;
    model->forwardKinematics(q.data(), poses.data());
    const int slider = model->linkIndex("slider"), plane = model->linkIndex("plane");
    CHECK((poses[slider].translation() - Eigen::Vector3d(1, 0.25, 0)).norm() < 1e-12);
    // planar x, y are in the slider frame, which is turned by 90 degrees: x -> world y, y -> world -x.
    CHECK((poses[plane].translation() - Eigen::Vector3d(1 - 0.2, 0.25 + 0.1, 0)).norm() < 1e-12);
    CHECK((poses[plane].linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);

    // floating: quaternion (not normalised on purpose) of 90 deg about x, translation (0, 0, 1).
    q[6] = 1.0;
    q[7] = 2.0 * std::sin(M_PI / 4);
    q[10] = 2.0 * std::cos(M_PI / 4);
    model->forwardKinematics(q.data(), poses.data());
    const Eigen::Isometry3d relative = poses[plane].inverse() * poses[model->linkIndex("free")];
    CHECK((relative.translation() - Eigen::Vector3d(0, 0, 1.5)).norm() < 1e-12);
    CHECK((relative.linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);

    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 5; ++trial)
    {
        std::vector<double> r = randomPositions(*model, rng);
        checkJacobian(*model, r, model->linkIndex("arm"), Eigen::Vector3d(0.1, 0.05, -0.02));
    }
}

TEST_CASE("Mimic joints follow multiplier and offset, also in the Jacobian", "[robot][kinematics]")
{
    const std::string text = urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/><mimic joint="j1" multiplier="-2" offset="0.1"/></joint>
  <joint name="j3" type="prismatic"><parent link="c"/><child link="d"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="j2" multiplier="0.5"/></joint>)");
    const auto model = RobotModel::fromStrings(text, "", PackageResolver(), ".");
    REQUIRE(model->variableCount() == 1);
    CHECK(model->joint(model->jointIndex("j2")).mimicJoint == model->jointIndex("j1"));
    CHECK(model->joint(model->jointIndex("j2")).variableCount == 0);
    const double q1 = 0.3;
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    model->forwardKinematics(&q1, poses.data());
    const double q2 = -2 * q1 + 0.1, q3 = 0.5 * q2;  // mimic of a mimic composes
    const Eigen::Vector3d expected = Eigen::Vector3d(std::cos(q1), std::sin(q1), 0) +
                                     (1 + q3) * Eigen::Vector3d(std::cos(q1 + q2), std::sin(q1 + q2), 0);
    CHECK((poses[model->linkIndex("d")].translation() - expected).norm() < 1e-12);
    checkJacobian(*model, {q1}, model->linkIndex("d"), Eigen::Vector3d(0.2, 0.1, 0));
}

TEST_CASE("FK, Jacobian and group state mapping do not allocate", "[robot][kinematics]")
{
    const auto model = RobotModel::load(robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.urdf",
                                        robotsDir() + "/ridgeback_ur10e/ridgeback_ur10e.srdf");
    const PlanningGroup& group = model->group("mobile_manipulator");
    const auto space = makeGroupStateSpace(*model, group);
    GroupStateMapping mapping(model, group, model->defaultPositions());
    ompl::base::ScopedState<> state(space);
    std::vector<Eigen::Isometry3d> poses(model->linkCount());
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model->variableCount());
    std::vector<double> q(model->variableCount(), 0.1);
    allocations = 0;
    countAllocations = true;
    for (int i = 0; i < 100; ++i)
    {
        q[0] = 0.01 * i;
        mapping.fromFull(*space, q.data(), state.get());
        mapping.toFull(*space, state.get(), q.data());
        model->forwardKinematics(q.data(), poses.data());
        model->jacobian(q.data(), model->linkIndex("tool0"), Eigen::Vector3d(0, 0, 0.1), J);
    }
    countAllocations = false;
    CHECK(allocations == 0);
    // The counter itself works:
    countAllocations = true;
    auto* probe = new std::vector<int>(10);
    countAllocations = false;
    delete probe;
    CHECK(allocations > 0);
}
