// The paper's cost L + 0.1 V + 0.01 A on hand-made paths, and the path adapters around it.

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl_mgs/path/JointWaypoints.h>
#include <ompl_mgs/path/PathCost.h>
#include <ompl_mgs/path/PathRecheck.h>
#include <ompl_mgs/path/TimeParameterization.h>

#include <catch2/catch.hpp>

using namespace ompl_mgs;
using Catch::Matchers::WithinAbs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    JointLimits unitLimits(unsigned int n, double v, double a)
    {
        return JointLimits{Eigen::VectorXd::Constant(n, v), Eigen::VectorXd::Constant(n, a),
                           std::vector<bool>(n)};
    }
}  // namespace

TEST_CASE("paper cost of a one-segment path, every sample worked out by hand")
{
    // d = 1, v = 1, a = 2 -> T = 1.5. Samples every 0.25 s at t = 0 ... 1.5:
    //   |v| = 0, .5, 1, 1, 1, .5, 0        -> V = 4
    //   |a| = 2, 2, 0, 0, 2, 2, 2          -> A = 10 (phases are half-open; the end sample decelerates)
    const Trajectory t = parameterizeTrapezoidal({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)},
                                                 unitLimits(1, 1.0, 2.0));
    const PathCost c = computePathCost(t, 0.25);
    CHECK(c.length == 1.0);
    CHECK(c.velocity == 4.0);
    CHECK(c.acceleration == 10.0);
    CHECK(c.total == 1.0 + 0.4 + 0.1);
}

TEST_CASE("paper cost uses Euclidean joint-space norms")
{
    // Displacement (3, 4) with limits proportional to it: the segment parameter moves exactly like the
    // one-joint case above, and every velocity and acceleration norm is 5 x that case's.
    Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b(2);
    b << 3.0, 4.0;
    JointLimits l = unitLimits(2, 1.0, 1.0);
    l.velocity << 3.0, 4.0;
    l.acceleration << 6.0, 8.0;
    const Trajectory t = parameterizeTrapezoidal({a, b}, l);
    CHECK(t.duration() == 1.5);
    const PathCost c = computePathCost(t, 0.25);
    CHECK(c.length == 5.0);
    CHECK_THAT(c.velocity, WithinAbs(20.0, 1e-12));
    CHECK_THAT(c.acceleration, WithinAbs(50.0, 1e-12));
    CHECK_THAT(jointPathLength({a, b, a}, {false, false}), WithinAbs(10.0, 1e-15));
    const PathCost weighted = computePathCost(t, 0.25, PathCostWeights{1.0, 0.0, 0.0});
    CHECK(weighted.total == 5.0);
}

TEST_CASE("a longer detour costs more; the same path costs the same bit for bit")
{
    Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b(2), c(2);
    b << 1.0, 0.0;
    c << 1.0, 1.0;
    const JointLimits l = unitLimits(2, 1.0, 2.0);
    const double direct = computePathCost(parameterizeTrapezoidal({a, c}, l), 0.1).total;
    const double detour = computePathCost(parameterizeTrapezoidal({a, b, c}, l), 0.1).total;
    CHECK(detour > direct);
    // Same input, same cost bit for bit.
    CHECK(computePathCost(parameterizeTrapezoidal({a, b, c}, l), 0.1).total == detour);
    CHECK_THROWS_AS(computePathCost(parameterizeTrapezoidal({a, c}, l), 0.0), std::invalid_argument);
}

TEST_CASE("OMPL paths become joint waypoints with SO(2) angles flagged")
{
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    CHECK(wrappingDimensions(*se2) == std::vector<bool>{false, false, true});
    auto rv = std::make_shared<ob::RealVectorStateSpace>(3);
    rv->setBounds(-1, 1);
    CHECK(wrappingDimensions(*rv) == std::vector<bool>(3, false));

    auto si = std::make_shared<ob::SpaceInformation>(rv);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    og::PathGeometric path(si);
    ob::ScopedState<> s(rv);
    s = std::vector<double>{0.1, 0.2, 0.3};
    path.append(s.get());
    s = std::vector<double>{-0.1, 0.5, 0.9};
    path.append(s.get());
    const std::vector<Eigen::VectorXd> w = jointWaypoints(*rv, path);
    REQUIRE(w.size() == 2);
    CHECK(w[1][2] == 0.9);
    CHECK(w[0][1] == 0.2);
}

TEST_CASE("fine re-check finds an obstacle that the coarse motion check steps over")
{
    auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
    rv->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(rv);
    // A thin wall at x in (0.52, 0.53): between the coarse checks at 0.5 and 0.6, on the fine one at 0.525.
    si->setStateValidityChecker(
        [](const ob::State* s)
        {
            const double x = s->as<ob::RealVectorStateSpace::StateType>()->values[0];
            return !(x > 0.52 && x < 0.53);
        });
    si->setStateValidityCheckingResolution(0.1);
    si->setup();
    auto makePath = [&](double from, double to)
    {
        og::PathGeometric path(si);
        ob::ScopedState<> s(rv);
        s = std::vector<double>{from};
        path.append(s.get());
        s = std::vector<double>{to};
        path.append(s.get());
        return path;
    };
    const og::PathGeometric through = makePath(0.0, 1.0);
    CHECK(through.check());  // the planner's resolution misses the wall
    CHECK_FALSE(isPathValidFine(*si, through, 4));
    CHECK(isPathValidFine(*si, through, 1));
    CHECK(isPathValidFine(*si, makePath(0.0, 0.5), 4));
    CHECK_FALSE(isPathValidFine(*si, makePath(0.0, 0.525), 1));  // an invalid end state
    CHECK_THROWS_AS(isPathValidFine(*si, through, 0), std::invalid_argument);
}
