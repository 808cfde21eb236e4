// Perturbed copies: within the noise bound, valid, reproducible per (seed, query, copy), and given up when no
// valid draw exists. Joint limits of a group from a hand-made URDF and the configuration.

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/path/GroupJointLimits.h>
#include <ompl_mgs/benchmark/QueryPerturbation.h>
#include <ompl_mgs/robot/GroupStateSpace.h>

#include <catch2/catch.hpp>

using namespace ompl_mgs;
namespace ob = ompl::base;

namespace
{
    /// A 2D square [-1, 1]^2 with a disc of radius 0.3 at the origin; start (-0.5, 0), goal (0.5, 0).
    ob::ProblemDefinitionPtr discProblem(bool everythingInvalid = false)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(-1.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            [everythingInvalid](const ob::State* s)
            {
                const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return !everythingInvalid && v[0] * v[0] + v[1] * v[1] > 0.09;
            });
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(space), goal(space);
        start = std::vector<double>{-0.5, 0.0};
        goal = std::vector<double>{0.5, 0.0};
        pdef->setStartAndGoalStates(start, goal, 0.01);
        return pdef;
    }
    std::vector<double> reals(const ob::ProblemDefinition& pdef, const ob::State* s)
    {
        std::vector<double> v;
        pdef.getSpaceInformation()->getStateSpace()->copyToReals(v, s);
        return v;
    }
    std::vector<double> goalOf(const ob::ProblemDefinition& pdef)
    {
        return reals(pdef, pdef.getGoal()->as<ob::GoalState>()->getState());
    }
}  // namespace

TEST_CASE("perturbed copies stay within the bound, are valid and reproducible")
{
    const ob::ProblemDefinitionPtr base = discProblem();
    PerturbationSpec spec;
    spec.count = 3;
    spec.size = 0.25;
    spec.seed = 5;
    std::vector<std::vector<double>> starts;
    for (unsigned int copy = 1; copy <= 3; ++copy)
    {
        const ob::ProblemDefinitionPtr p = perturbedProblem(base, spec, "disc_0001", copy);
        REQUIRE(p);
        const std::vector<double> s = reals(*p, p->getStartState(0));
        const std::vector<double> g = goalOf(*p);
        CHECK(std::abs(s[0] + 0.5) <= 0.25);
        CHECK(std::abs(s[1]) <= 0.25);
        CHECK(std::abs(g[0] - 0.5) <= 0.25);
        CHECK(p->getSpaceInformation()->isValid(p->getStartState(0)));
        CHECK(p->getGoal()->as<ob::GoalState>()->getThreshold() == 0.01);
        // Same (seed, query, copy): the same copy, bit for bit.
        const ob::ProblemDefinitionPtr again = perturbedProblem(base, spec, "disc_0001", copy);
        CHECK(reals(*again, again->getStartState(0)) == s);
        CHECK(goalOf(*again) == g);
        starts.push_back(s);
    }
    CHECK(starts[0] != starts[1]);
    CHECK(starts[1] != starts[2]);
    // Another query name or seed gives other noise.
    CHECK(reals(*base, perturbedProblem(base, spec, "disc_0002", 1)->getStartState(0)) != starts[0]);
    spec.seed = 6;
    CHECK(reals(*base, perturbedProblem(base, spec, "disc_0001", 1)->getStartState(0)) != starts[0]);
    CHECK(perturbationSeed(5, "disc_0001", 1) == perturbationSeed(5, "disc_0001", 1));
    CHECK(perturbationSeed(5, "disc_0001", 1) != perturbationSeed(5, "disc_0001", 2));
}

TEST_CASE("a copy without a valid draw is given up")
{
    PerturbationSpec spec;
    spec.count = 1;
    spec.size = 0.1;
    spec.attempts = 20;
    CHECK_FALSE(perturbedProblem(discProblem(true), spec, "disc_0001", 1));
}

TEST_CASE("group joint limits: URDF velocities, configured accelerations, defaults and scales")
{
    const std::string urdf = R"(<robot name="two">
  <link name="base"/><link name="a"/><link name="b"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="2"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
</robot>)";
    const std::string srdf =
        R"(<robot name="two"><group name="arm"><joint name="j1"/><joint name="j2"/></group></robot>)";
    const auto robot = RobotModel::fromStrings(urdf, srdf, PackageResolver(), ".");
    const PlanningGroup& group = robot->group("arm");
    const ob::StateSpacePtr space = makeGroupStateSpace(*robot, group);
    TimingSpec timing;
    timing.defaultVelocity = 0.5;
    timing.defaultAcceleration = 3.0;
    timing.velocityScale = 0.5;
    timing.accelerationLimits = {{"j1", 8.0}};
    const JointLimits limits = groupJointLimits(*robot, group, *space, timing, "cfg.yaml");
    REQUIRE(limits.dimension() == 2);
    CHECK(limits.velocity[0] == 1.0);   // 2 (URDF) x 0.5
    CHECK(limits.velocity[1] == 0.25);  // no URDF velocity: 0.5 x 0.5
    CHECK(limits.acceleration[0] == 8.0);
    CHECK(limits.acceleration[1] == 3.0);
    CHECK(limits.wraps == std::vector<bool>{false, true});

    timing.accelerationLimits = {{"j9", 1.0}};
    try
    {
        groupJointLimits(*robot, group, *space, timing, "cfg.yaml");
        FAIL("an unknown joint was accepted");
    }
    catch (const InputError& e)
    {
        CHECK(e.where() == "cfg.yaml: time_parameterization.acceleration_limits.j9");
    }
}
