// Time parameterisation: exact durations and peak velocities of hand-computed trapezoidal profiles.

#include <ompl_mgs/path/TimeParameterization.h>
#include <ompl_mgs/path/TrapezoidalProfile.h>

#include <catch2/catch.hpp>
#include <cmath>

using namespace ompl_mgs;
using Catch::Matchers::WithinAbs;

namespace
{
    JointLimits limits(std::initializer_list<double> v, std::initializer_list<double> a,
                       std::vector<bool> wraps = {})
    {
        JointLimits l;
        l.velocity = Eigen::VectorXd::Map(std::data(v), static_cast<Eigen::Index>(v.size()));
        l.acceleration = Eigen::VectorXd::Map(std::data(a), static_cast<Eigen::Index>(a.size()));
        l.wraps = wraps.empty() ? std::vector<bool>(v.size(), false) : wraps;
        return l;
    }
    Eigen::VectorXd vec(std::initializer_list<double> x)
    {
        return Eigen::VectorXd::Map(std::data(x), static_cast<Eigen::Index>(x.size()));
    }
}  // namespace

TEST_CASE("trapezoidal profile reaching the velocity bound")
{
    // d = 1, v = 1, a = 2: ramps of 0.5 s (0.25 each), cruise 0.5 at 1 -> 1.5 s.
    TrapezoidalProfile p(1.0, 1.0, 2.0);
    CHECK(p.duration() == 1.5);
    CHECK(p.accelerationTime() == 0.5);
    CHECK(p.cruiseTime() == 0.5);
    CHECK(p.peakVelocity() == 1.0);
    CHECK(p.sample(0.5).position == 0.25);
    CHECK(p.sample(0.25).velocity == 0.5);
    CHECK(p.sample(0.25).acceleration == 2.0);
    CHECK(p.sample(0.75).acceleration == 0.0);
    CHECK(p.sample(1.25).acceleration == -2.0);
    CHECK(p.sample(1.5).position == 1.0);
    CHECK(p.sample(1.5).velocity == 0.0);
    CHECK(p.sample(7.0).position == 1.0);
}

TEST_CASE("triangular profile when the velocity bound is out of reach")
{
    // d = 0.25, v = 1, a = 2: t = sqrt(d / a) each way, apex sqrt(d a).
    TrapezoidalProfile p(0.25, 1.0, 2.0);
    CHECK_THAT(p.duration(), WithinAbs(2.0 * std::sqrt(0.125), 1e-15));
    CHECK_THAT(p.peakVelocity(), WithinAbs(std::sqrt(0.5), 1e-15));
    CHECK(p.cruiseTime() == 0.0);
    CHECK_THAT(p.sample(p.duration() / 2).position, WithinAbs(0.125, 1e-15));
}

TEST_CASE("profile rejects bad bounds")
{
    CHECK_THROWS_AS(TrapezoidalProfile(-1.0, 1.0, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(TrapezoidalProfile(1.0, 0.0, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(TrapezoidalProfile(1.0, 1.0, std::nan("")), std::invalid_argument);
    CHECK(TrapezoidalProfile(0.0, 1.0, 1.0).duration() == 0.0);
}

TEST_CASE("two-point trajectory: duration and peak velocity, joints synchronised")
{
    // Joint 0 moves 1 rad (limits v 1, a 2 -> 1.5 s); joint 1 moves 0.5 and must take the same 1.5 s.
    const Trajectory t =
        parameterizeTrapezoidal({vec({0.0, 0.0}), vec({1.0, 0.5})}, limits({1.0, 1.0}, {2.0, 2.0}));
    REQUIRE(t.segments().size() == 1);
    CHECK(t.duration() == 1.5);
    CHECK(t.peakJointVelocity(0) == 1.0);
    CHECK(t.peakJointVelocity(1) == 0.5);
    Eigen::VectorXd q(2), qd(2), qdd(2);
    t.sample(0.75, q, qd, qdd);
    CHECK(q[0] == 0.5);
    CHECK(q[1] == 0.25);
    CHECK(qd[0] == 1.0);
    CHECK(qdd[0] == 0.0);
    t.sample(1.5, q, qd, qdd);
    CHECK(q[0] == 1.0);
    CHECK(q[1] == 0.5);
}

TEST_CASE("the most constrained joint sets the pace")
{
    // Joint 1 is slower (v 0.5): it needs 0.5 / 0.5 + 0.5 / 2 ... with d = 1: ramp 0.25 s, cruise 1.75 s.
    const Trajectory t =
        parameterizeTrapezoidal({vec({0.0, 0.0}), vec({1.0, 1.0})}, limits({1.0, 0.5}, {2.0, 2.0}));
    CHECK(t.duration() == 2.25);
    CHECK(t.peakJointVelocity(0) == 0.5);
    CHECK(t.peakJointVelocity(1) == 0.5);
}

TEST_CASE("segments stop at every waypoint; repeated waypoints take no time")
{
    const Trajectory t =
        parameterizeTrapezoidal({vec({0.0}), vec({1.0}), vec({1.0}), vec({0.0})}, limits({1.0}, {2.0}));
    REQUIRE(t.segments().size() == 2);
    CHECK(t.duration() == 3.0);
    Eigen::VectorXd q(1), qd(1), qdd(1);
    t.sample(1.5, q, qd, qdd);  // boundary: start of the second segment, at rest, accelerating backwards
    CHECK(q[0] == 1.0);
    CHECK(qd[0] == 0.0);
    CHECK(qdd[0] == -2.0);
    t.sample(2.25, q, qd, qdd);
    CHECK(qd[0] == -1.0);
}

TEST_CASE("wrapping joints take the short way round")
{
    const Trajectory t =
        parameterizeTrapezoidal({vec({3.0}), vec({-3.0})}, limits({1.0}, {2.0}, std::vector<bool>{true}));
    REQUIRE(t.segments().size() == 1);
    CHECK_THAT(t.segments()[0].delta[0], WithinAbs(2.0 * M_PI - 6.0, 1e-12));
    Eigen::VectorXd q(1), qd(1), qdd(1);
    t.sample(t.duration(), q, qd, qdd);
    CHECK_THAT(q[0], WithinAbs(-3.0, 1e-12));
}

TEST_CASE("a path that never moves is one rest sample")
{
    const Trajectory t = parameterizeTrapezoidal({vec({0.3})}, limits({1.0}, {1.0}));
    CHECK(t.duration() == 0.0);
    Eigen::VectorXd q(1), qd(1), qdd(1);
    t.sample(0.0, q, qd, qdd);
    CHECK(q[0] == 0.3);
    CHECK(qd[0] == 0.0);
}

TEST_CASE("bad limits and dimensions are rejected")
{
    CHECK_THROWS_AS(parameterizeTrapezoidal({vec({0.0}), vec({1.0})}, limits({0.0}, {1.0})),
                    std::invalid_argument);
    CHECK_THROWS_AS(parameterizeTrapezoidal({vec({0.0}), vec({1.0, 2.0})}, limits({1.0}, {1.0})),
                    std::invalid_argument);
    CHECK_THROWS_AS(parameterizeTrapezoidal({}, limits({1.0}, {1.0})), std::invalid_argument);
}
