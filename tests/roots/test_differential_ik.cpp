// Differential IK on the Panda and the planar arm: reachable targets, limits, unreachable targets,
// determinism.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/DifferentialIK.h>

#include <catch2/catch.hpp>

#include "RootsTestRobots.h"

using ompl_mgs::DifferentialIK;

namespace
{
    bool withinLimits(const ompl_mgs::RobotModel& model, const ompl_mgs::PlanningGroup& group,
                      const std::vector<double>& q)
    {
        for (int v : group.variables)
        {
            const std::size_t i = static_cast<std::size_t>(v);
            if (model.variableBounded(i) && (q[i] < model.variableLower(i) || q[i] > model.variableUpper(i)))
                return false;
        }
        return true;
    }
}  // namespace

TEST_CASE("Panda: position IK reaches FK of random configurations from several seeds", "[roots][ik]")
{
    const auto model = roots_test::panda();
    const auto& group = model->group("panda_arm");
    DifferentialIK ik(model, group);
    std::mt19937 rng(11);
    std::size_t solved = 0, attempts = 0;
    for (int target = 0; target < 20; ++target)
    {
        const std::vector<double> goal = roots_test::randomPositions(*model, group, rng);
        const Eigen::Vector3d p = ik.controlledPose(goal.data()).translation();
        for (int seed = 0; seed < 3; ++seed)
        {
            std::vector<double> q =
                seed == 0 ? model->defaultPositions() : roots_test::randomPositions(*model, group, rng);
            const auto result = ik.solvePosition(p, q.data());
            ++attempts;
            CHECK(withinLimits(*model, group, q));
            // The reported residual is the real one at the returned configuration.
            CHECK(std::abs((ik.controlledPose(q.data()).translation() - p).norm() - result.positionError) <
                  1e-12);
            if (result.success)
            {
                ++solved;
                CHECK(result.positionError <= ik.options().positionTolerance);
            }
        }
    }
    // Seven joints for three coordinates: nearly every reachable target is found from any seed.
    CHECK(solved >= attempts * 9 / 10);
}

TEST_CASE("Panda: full-pose IK reaches FK of random configurations", "[roots][ik]")
{
    const auto model = roots_test::panda();
    const auto& group = model->group("panda_arm");
    DifferentialIK ik(model, group);
    std::mt19937 rng(5);
    std::size_t solved = 0;
    const int targets = 20;
    for (int target = 0; target < targets; ++target)
    {
        std::vector<double> goal = roots_test::randomPositions(*model, group, rng);
        const Eigen::Isometry3d pose = ik.controlledPose(goal.data());
        // Seed near the answer (as the root selector's chained seeds are): perturb each joint by 0.3 rad.
        std::vector<double> q = goal;
        for (int v : group.variables)
            q[static_cast<std::size_t>(v)] += (ompl_mgs::uniformUnit(rng) - 0.5) * 0.6;
        for (int v : group.variables)
        {
            const std::size_t i = static_cast<std::size_t>(v);
            q[i] = std::min(std::max(q[i], model->variableLower(i)), model->variableUpper(i));
        }
        const auto result = ik.solvePose(pose, q.data());
        CHECK(withinLimits(*model, group, q));
        if (result.success)
        {
            ++solved;
            const Eigen::Isometry3d reached = ik.controlledPose(q.data());
            CHECK((reached.translation() - pose.translation()).norm() <= 1e-3);
            CHECK(Eigen::AngleAxisd(reached.linear() * pose.linear().transpose()).angle() <= 1e-2);
        }
    }
    CHECK(solved >= targets * 8 / 10);
}

TEST_CASE("Planar arm: exact reachable targets, an unreachable one fails with its residual", "[roots][ik]")
{
    const auto model = roots_test::planarArm();
    const auto& group = model->group("arm");
    DifferentialIK ik(model, group);
    std::vector<double> q = model->defaultPositions();
    // Links 0.4 + 0.3 + 0.2: the tip starts at (0.9, 0, 0).
    CHECK(ik.controlledPose(q.data()).translation().isApprox(Eigen::Vector3d(0.9, 0, 0)));
    for (const Eigen::Vector3d& target :
         {Eigen::Vector3d(0.5, 0.3, 0), Eigen::Vector3d(-0.2, 0.6, 0), Eigen::Vector3d(0.1, -0.4, 0)})
    {
        std::vector<double> x = model->defaultPositions();
        const auto r = ik.solvePosition(target, x.data());
        CHECK(r.success);
        CHECK((ik.controlledPose(x.data()).translation() - target).norm() <= 1e-3);
    }
    // 1.2 m away: beyond the 0.9 m reach. Best effort is the arm stretched toward it, 0.3 m short.
    std::vector<double> x = model->defaultPositions();
    x[0] = 0.3;
    const auto far = ik.solvePosition(Eigen::Vector3d(0, 1.2, 0), x.data());
    CHECK(!far.success);
    CHECK(far.positionError == Approx(0.3).margin(2e-3));
    CHECK(far.iterations > 0);
    // Out of the plane: the z error can never shrink.
    std::vector<double> y = model->defaultPositions();
    const auto up = ik.solvePosition(Eigen::Vector3d(0.5, 0.2, 0.1), y.data());
    CHECK(!up.success);
    CHECK(up.positionError == Approx(0.1).margin(1e-3));
}

TEST_CASE("IK respects joint limits and is deterministic", "[roots][ik]")
{
    const auto model = roots_test::planarArm();
    const auto& group = model->group("arm");
    DifferentialIK ik(model, group);
    // (-0.9, 0.0) needs joint1 = pi with the arm straight: outside [-3.1, 3.1]. The best answer keeps joint 1
    // inside its limits and bends the others.
    std::vector<double> q = model->defaultPositions();
    q[0] = 3.0;
    ik.solvePosition(Eigen::Vector3d(-0.9, -0.0, 0), q.data());
    CHECK(q[0] <= 3.1);
    CHECK(q[0] >= -3.1);
    for (int i = 1; i < 3; ++i)
        CHECK(std::abs(q[static_cast<std::size_t>(i)]) <= 3.1);

    std::vector<double> a = model->defaultPositions(), b = model->defaultPositions();
    const auto ra = ik.solvePosition(Eigen::Vector3d(0.2, 0.5, 0), a.data());
    const auto rb = ik.solvePosition(Eigen::Vector3d(0.2, 0.5, 0), b.data());
    CHECK(a == b);  // bit for bit
    CHECK(ra.iterations == rb.iterations);

    CHECK_THROWS_AS(DifferentialIK(model, group, "no_such_link"), ompl_mgs::InputError);
}
