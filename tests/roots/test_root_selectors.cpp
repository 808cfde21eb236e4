// GoalRootSelector, FixedRootSelector and NoRootSelector on a 2D unit square with a disc obstacle.

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/FixedRootSelector.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/NoRootSelector.h>

#include <catch2/catch.hpp>

#include "support/DiscWorld.h"

namespace ob = ompl::base;

namespace
{
    using ompl_mgs::test::discWorld;

    ob::ScopedState<> at(const ob::SpaceInformationPtr& si, double x, double y)
    {
        ob::ScopedState<> s(si->getStateSpace());
        s[0] = x;
        s[1] = y;
        return s;
    }
}  // namespace

TEST_CASE("NoRootSelector returns nothing", "[roots]")
{
    auto si = discWorld();
    auto start = at(si, 0.1, 0.1);
    ompl_mgs::NoRootSelector none;
    ompl_mgs::RootRequest request{si, start.get(), {}, nullptr, 9};
    CHECK(none.selectRoots(request).empty());
    CHECK(none.name() == "none");
}

TEST_CASE("GoalRootSelector keeps valid goals in order, up to the budget", "[roots]")
{
    auto si = discWorld();
    auto start = at(si, 0.1, 0.1);
    auto g1 = at(si, 0.9, 0.9);
    auto gBad = at(si, 0.5, 0.5);
    auto g2 = at(si, 0.9, 0.1);
    auto g3 = at(si, 0.1, 0.9);
    ompl_mgs::GoalRootSelector selector;
    ompl_mgs::RootRequest request{si, start.get(), {g1.get(), gBad.get(), g2.get(), g3.get()}, nullptr, 2};
    auto roots = selector.selectRoots(request);
    REQUIRE(roots.size() == 2);
    CHECK(roots[0] == g1);
    CHECK(roots[1] == g2);
    CHECK(selector.lastStats().goalRoots == 2);

    SECTION("from an OMPL GoalStates when goalStates is empty")
    {
        ob::GoalStates goals(si);
        goals.addState(g3);
        goals.addState(g1);
        ompl_mgs::RootRequest fromGoal{si, start.get(), {}, &goals, 5};
        auto r = selector.selectRoots(fromGoal);
        REQUIRE(r.size() == 2);
        CHECK(r[0] == g3);
        CHECK(r[1] == g1);
    }
    SECTION("from an OMPL GoalState")
    {
        ob::GoalState goal(si);
        goal.setState(g2);
        ompl_mgs::RootRequest fromGoal{si, start.get(), {}, &goal, 5};
        auto r = selector.selectRoots(fromGoal);
        REQUIRE(r.size() == 1);
        CHECK(r[0] == g2);
    }
    SECTION("budget zero")
    {
        request.maxRoots = 0;
        CHECK(selector.selectRoots(request).empty());
    }
}

TEST_CASE("FixedRootSelector drops invalid roots and rejects wrong sizes", "[roots]")
{
    auto si = discWorld();
    auto start = at(si, 0.1, 0.1);
    ompl_mgs::RootRequest request{si, start.get(), {}, nullptr, 2};
    {
        // (0.5,0.5) collides, (1.5,0.2) is out of bounds.
        ompl_mgs::FixedRootSelector fixed({{0.5, 0.5}, {0.2, 0.8}, {1.5, 0.2}, {0.8, 0.2}, {0.8, 0.8}});
        auto roots = fixed.selectRoots(request);
        REQUIRE(roots.size() == 2);
        CHECK(roots[0] == at(si, 0.2, 0.8));
        CHECK(roots[1] == at(si, 0.8, 0.2));
    }
    {
        ompl_mgs::FixedRootSelector wrong({{0.2, 0.8}, {0.1, 0.2, 0.3}}, "config.yaml: roots");
        try
        {
            wrong.selectRoots(request);
            FAIL("expected InputError");
        }
        catch (const ompl_mgs::InputError& e)
        {
            CHECK(e.where() == "config.yaml: roots: root 1");
        }
    }
}
