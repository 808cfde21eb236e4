// SeededPathSimplifier: the same seed gives the same shortcut path bit for bit (what makes a deterministic
// planner's benchmark paths identical across runs); the seed is what varies the result; paths stay valid and
// never get longer.
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/path/SeededPathSimplifier.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "support/DiscWorld.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /// The disc world, checked finely: shortcuts must go around the disc.
    ob::SpaceInformationPtr disc()
    {
        return ompl_mgs::test::discWorld(0.002);
    }

    /// The path through the given (x, y) waypoints.
    og::PathGeometric pathThrough(const ob::SpaceInformationPtr& si,
                                  const std::vector<std::pair<double, double>>& waypoints)
    {
        og::PathGeometric path(si);
        ob::State* s = si->allocState();
        for (const auto& [x, y] : waypoints)
        {
            double* p = s->as<ob::RealVectorStateSpace::StateType>()->values;
            p[0] = x;
            p[1] = y;
            path.append(s);
        }
        si->freeState(s);
        return path;
    }

    /// A valid zig-zag over the disc from its left to its right, 41 waypoints: no straight shortcut exists,
    /// so where the random shortcuts land shows in the result.
    og::PathGeometric zigzag(const ob::SpaceInformationPtr& si)
    {
        std::vector<std::pair<double, double>> waypoints;
        for (int i = 0; i <= 40; ++i)
        {
            const double angle = M_PI * (1.0 - i / 40.0);
            const double radius = 0.3 + ((i % 2 == 0) ? 0.04 : -0.04);
            waypoints.emplace_back(0.5 + radius * std::cos(angle), 0.5 + radius * std::sin(angle));
        }
        return pathThrough(si, waypoints);
    }

    std::vector<double> values(const og::PathGeometric& path)
    {
        std::vector<double> v;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double* p = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            v.insert(v.end(), p, p + 2);
        }
        return v;
    }

    std::vector<double> simplified(const ob::SpaceInformationPtr& si, std::uint32_t seed)
    {
        og::PathGeometric path = zigzag(si);
        CHECK(ompl_mgs::SeededPathSimplifier(si, ob::GoalPtr(), seed).simplifyDeterministically(path));
        CHECK(path.check());
        CHECK(path.length() <= zigzag(si).length() + 1e-12);
        return values(path);
    }
}  // namespace

TEST_CASE("Seeded shortcutting: same seed, same path bit for bit", "[benchmark][simplifier]")
{
    const auto si = disc();
    REQUIRE(zigzag(si).check());
    const std::vector<double> a = simplified(si, 7);
    const std::vector<double> b = simplified(si, 7);
    REQUIRE(a.size() == b.size());
    CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
    CHECK(a.size() < values(zigzag(si)).size());  // it did shortcut

    // reseed() restarts the sequence: one simplifier, two paths, the same result.
    ompl_mgs::SeededPathSimplifier simplifier(si, ob::GoalPtr(), 7);
    og::PathGeometric first = zigzag(si), second = zigzag(si);
    simplifier.simplifyDeterministically(first);
    simplifier.reseed(7);
    simplifier.simplifyDeterministically(second);
    CHECK(values(first) == values(second));
    CHECK(values(first) == a);
}

TEST_CASE("Seeded shortcutting: where no step needs repair, OMPL's simplifyMax result bit for bit",
          "[benchmark][simplifier]")
{
    const auto si = disc();
    og::PathGeometric ompl = zigzag(si);
    ompl_mgs::SeededPathSimplifier(si, ob::GoalPtr(), 7).simplifyMax(ompl);
    CHECK(values(ompl) == simplified(si, 7));

    // With a goal the simplifier can sample, the better-goal step joins the shortcut rounds.
    auto goal = std::make_shared<ob::GoalState>(si);
    goal->setState(zigzag(si).getStates().back());
    og::PathGeometric withGoalOmpl = zigzag(si), withGoalOurs = zigzag(si);
    ompl_mgs::SeededPathSimplifier(si, goal, 11).simplifyMax(withGoalOmpl);
    CHECK(ompl_mgs::SeededPathSimplifier(si, goal, 11).simplifyDeterministically(withGoalOurs));
    CHECK(values(withGoalOurs) == values(withGoalOmpl));
    CHECK(values(withGoalOurs) != values(zigzag(si)));
}

TEST_CASE("Seeded shortcutting: the seed is what varies the draws", "[benchmark][simplifier]")
{
    const auto si = disc();
    const std::vector<double> reference = simplified(si, 1);
    bool differs = false;
    for (std::uint32_t seed = 2; seed <= 12 && !differs; ++seed)
        differs = simplified(si, seed) != reference;
    CHECK(differs);
}

TEST_CASE("Simplifier seeds from names are FNV-1a", "[benchmark][simplifier]")
{
    CHECK(ompl_mgs::simplifierSeed("") == 2166136261u);
    CHECK(ompl_mgs::simplifierSeed("a") == 0xe40c292cu);
    CHECK(ompl_mgs::simplifierSeed("panda_shelf_0001") != ompl_mgs::simplifierSeed("panda_shelf_0002"));
}

namespace
{
    /// A U-turn over a block (x in [0.3, 0.7], y < 0.6) with a thin wall above it (|x - 0.5| < 0.005),
    /// checked coarsely (a motion of length 0.8 at three points). The path's crossing segment passes the
    /// checks, but its midpoint lies in the wall: smoothing subdivides there and leaves a state in collision,
    /// the case where OMPL's simplifyMax repairs by random resampling.
    ob::SpaceInformationPtr thinWallWorld()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            [](const ob::State* s)
            {
                const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
                const bool block = x[0] >= 0.3 && x[0] <= 0.7 && x[1] < 0.6;
                const bool wall = std::abs(x[0] - 0.5) < 0.005 && x[1] >= 0.6;
                return !block && !wall;
            });
        si->setStateValidityCheckingResolution(0.25);
        si->setup();
        return si;
    }

    og::PathGeometric uTurn(const ob::SpaceInformationPtr& si)
    {
        return pathThrough(si, {{0.1, 0.1}, {0.1, 0.8}, {0.9, 0.8}, {0.9, 0.1}});
    }
}  // namespace

TEST_CASE("Seeded shortcutting: a smoothing step that leaves a state in collision is undone, not resampled",
          "[benchmark][simplifier]")
{
    // OMPL's repair draws from a UniformValidStateSampler; counting the state samplers the space hands out
    // shows whether any simplification drew one.
    const auto si = thinWallWorld();
    unsigned int samplers = 0;
    si->getStateSpace()->setStateSamplerAllocator(
        [&samplers](const ob::StateSpace* space)
        {
            ++samplers;
            return std::make_shared<ob::RealVectorStateSampler>(space);
        });
    REQUIRE(uTurn(si).check());
    {
        // The case is real: OMPL's smoothing alone puts a state into the wall, and simplifyMax resamples it.
        og::PathGeometric smoothed = uTurn(si);
        og::PathSimplifier(si).smoothBSpline(smoothed, 3, smoothed.length() / 100.0);
        REQUIRE_FALSE(smoothed.check());
        og::PathGeometric repaired = uTurn(si);
        ompl_mgs::SeededPathSimplifier(si, ob::GoalPtr(), 7).simplifyMax(repaired);
        REQUIRE(samplers > 0);
    }
    samplers = 0;
    std::vector<std::vector<double>> results;
    for (int i = 0; i < 2; ++i)
    {
        og::PathGeometric path = uTurn(si);
        CHECK(ompl_mgs::SeededPathSimplifier(si, ob::GoalPtr(), 7).simplifyDeterministically(path));
        CHECK(path.check());
        CHECK(path.length() <= uTurn(si).length() + 1e-12);
        results.push_back(values(path));
    }
    CHECK(samplers == 0);
    CHECK(results[1] == results[0]);
}
