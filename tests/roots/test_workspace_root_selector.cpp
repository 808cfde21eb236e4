// WorkspaceRootSelector and the task-space heuristics on a Panda with a wall.

#include <ompl_mgs/roots/EndEffectorPositionProvider.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>

#include <catch2/catch.hpp>

#include "PandaWallProblem.h"

using namespace ompl_mgs;

namespace
{
    WorkspaceRootSelector makeSelector(const roots_test::PandaProblem& p)
    {
        return WorkspaceRootSelector(p.model, p.group, p.checker->mapping(), workspaceObstacles(*p.world));
    }

    bool sameStates(const std::vector<ompl::base::ScopedState<>>& a,
                    const std::vector<ompl::base::ScopedState<>>& b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].reals() != b[i].reals())
                return false;
        return true;
    }
}  // namespace

TEST_CASE("Workspace roots around a wall: valid, within budget, counted, deterministic", "[roots][selector]")
{
    const auto p = roots_test::pandaWallProblem(true);
    REQUIRE(p.si->isValid(p.start->get()));
    REQUIRE(p.si->isValid(p.goal->get()));
    WorkspaceRootSelector selector = makeSelector(p);
    RootRequest request{p.si, p.start->get(), {p.goal->get()}, nullptr, 9};
    const auto roots = selector.selectRoots(request);
    const RootSelectionStats stats = selector.lastStats();

    REQUIRE(!roots.empty());
    CHECK(roots.size() <= 9);
    CHECK(roots.front() == *p.goal);  // the goal state is the first root
    for (const auto& r : roots)
        CHECK(p.si->isValid(r.get()));
    // The wall makes the BFS branch: there are attractors.
    CHECK(stats.attractorsFound > 0);
    CHECK(stats.attractorsFound == selector.attractors().size());
    CHECK(stats.ikFailures + stats.invalidConfigurations + stats.attractorsValid == stats.attractorsFound);
    CHECK(stats.goalRoots == 1);
    CHECK(stats.rootsReturned == roots.size());
    CHECK(roots.size() == 1 + std::min<std::size_t>(8, stats.attractorsValid));
    std::size_t marked = 0;
    for (const auto& a : selector.attractors())
    {
        CHECK((!a.root || a.valid));
        CHECK((!a.valid || a.ikSucceeded));
        marked += a.root ? 1 : 0;
        CHECK(a.cell < selector.grid().cellCount());
    }
    CHECK(marked + 1 == roots.size());
    CHECK(stats.seconds >= stats.gridSeconds + stats.bfsSeconds);

    // Deterministic: the same selector again (grid cached) and a fresh one give the same roots, bit for bit.
    const auto again = selector.selectRoots(request);
    CHECK(selector.lastStats().gridSeconds == 0.0);
    CHECK(sameStates(roots, again));
    WorkspaceRootSelector fresh = makeSelector(p);
    CHECK(sameStates(roots, fresh.selectRoots(request)));

    SECTION("a small budget clusters the attractors")
    {
        RootRequest small = request;
        small.maxRoots = 3;
        const auto few = selector.selectRoots(small);
        CHECK(few.size() <= 3);
        CHECK(few.front() == *p.goal);
        for (const auto& r : few)
            CHECK(p.si->isValid(r.get()));
        if (selector.lastStats().attractorsValid >= 2)
            CHECK(few.size() == 3);
    }
    SECTION("the distance field is zero at the goal and grows around the wall")
    {
        const auto field = selector.distanceField();
        REQUIRE(field);
        CHECK(field->distance(selector.goalPosition()) == 0.0);
        auto provider = std::make_shared<EndEffectorPositionProvider>(p.model, p.group, p.checker->mapping(),
                                                                      p.si->getStateSpace());
        const Eigen::Vector3d startEe = (*provider)(p.start->get());
        const Eigen::Vector3d goalEe = (*provider)(p.goal->get());
        CHECK((goalEe - selector.goalPosition()).norm() < 1e-12);
        // 26-connected steps: never shorter than the Chebyshev distance (less one cell for the rounding to
        // cell centres), never longer than the Manhattan one plus the wall's detour.
        const double chebyshev = (startEe - goalEe).cwiseAbs().maxCoeff();
        CHECK(field->distance(startEe) >= chebyshev - ARM_VOXEL_SIZE);
        CHECK(field->distance(startEe) <= (startEe - goalEe).cwiseAbs().sum() + 1.0);
        double xyz[3];
        provider->endEffectorPosition(p.start->get(), xyz);
        CHECK(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]) == startEe);
    }
}

TEST_CASE("Workspace roots in free space: no wall, no attractor except the goal's", "[roots][selector]")
{
    const auto p = roots_test::pandaWallProblem(false);
    WorkspaceRootSelector selector = makeSelector(p);
    RootRequest request{p.si, p.start->get(), {p.goal->get()}, nullptr, 9};
    const auto roots = selector.selectRoots(request);
    CHECK(selector.lastStats().attractorsFound == 0);
    REQUIRE(roots.size() == 1);
    CHECK(roots.front() == *p.goal);

    SECTION("budget zero gives nothing")
    {
        request.maxRoots = 0;
        CHECK(selector.selectRoots(request).empty());
    }
}

TEST_CASE("Workspace roots stop when the termination condition fires, and are the same when it does not",
          "[roots][selector]")
{
    const auto p = roots_test::pandaWallProblem(true);
    RootRequest request{p.si, p.start->get(), {p.goal->get()}, nullptr, 9};
    WorkspaceRootSelector reference = makeSelector(p);
    const auto all = reference.selectRoots(request);
    REQUIRE(reference.lastStats().attractorsFound >= 2);
    CHECK(!reference.lastStats().stopped);

    SECTION("a condition that never fires changes nothing, bit for bit")
    {
        const ompl::base::PlannerTerminationCondition never([] { return false; });
        request.ptc = &never;
        WorkspaceRootSelector selector = makeSelector(p);
        CHECK(sameStates(all, selector.selectRoots(request)));
        CHECK(!selector.lastStats().stopped);
        CHECK(selector.attractors().size() == reference.attractors().size());
    }
    SECTION("a condition already true: the goal root alone, no grid, no BFS, no IK")
    {
        const ompl::base::PlannerTerminationCondition fired([] { return true; });
        request.ptc = &fired;
        WorkspaceRootSelector selector = makeSelector(p);
        const auto roots = selector.selectRoots(request);
        REQUIRE(roots.size() == 1);
        CHECK(roots.front() == *p.goal);
        CHECK(selector.lastStats().stopped);
        CHECK(selector.attractors().empty());
        CHECK(selector.gridSeconds() == 0.0);
        CHECK(!selector.goalField()->prepared());
    }
    SECTION("a condition that fires during the IK: the attractors tried so far, then no more")
    {
        // A condition that never fires is asked once per attractor after the stages (grid, BFS): counted,
        // it tells how many questions come before the IK. Fire on the one after the first attractor's.
        int counted = 0;
        const ompl::base::PlannerTerminationCondition counting([&counted] { return ++counted < 0; });
        request.ptc = &counting;
        WorkspaceRootSelector probe = makeSelector(p);
        probe.selectRoots(request);
        const int beforeIk = counted - static_cast<int>(probe.attractors().size());
        REQUIRE(beforeIk >= 2);
        int calls = 0;
        const ompl::base::PlannerTerminationCondition later([&] { return ++calls > beforeIk + 1; });
        request.ptc = &later;
        WorkspaceRootSelector selector = makeSelector(p);
        const auto roots = selector.selectRoots(request);
        CHECK(selector.lastStats().stopped);
        REQUIRE(selector.attractors().size() == 1);
        CHECK(selector.attractors().front().cell == reference.attractors().front().cell);
        CHECK(roots.size() == 1 + (selector.attractors().front().valid ? 1 : 0));
        CHECK(roots.front() == *p.goal);
    }
}
