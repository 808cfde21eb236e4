// RetreatRootSelector on the Panda: the goal first, then the state the hand reaches drawn straight back
// along its approach axis, as far as the way is free; budget, termination and settings.

#include <fcl/geometry/shape/box.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/DifferentialIK.h>
#include <ompl_mgs/roots/RetreatRootSelector.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "PandaWallProblem.h"

namespace ob = ompl::base;

namespace
{
    using roots_test::PandaProblem;

    ompl_mgs::GroupStateMapping mappingOf(const PandaProblem& p)
    {
        return ompl_mgs::GroupStateMapping(p.model, p.group, p.startPositions);
    }

    /// The hand's pose at a state of the problem's space.
    Eigen::Isometry3d handPose(const PandaProblem& p, const ob::State* state)
    {
        std::vector<double> positions(p.model->variableCount());
        mappingOf(p).toFull(*p.si->getStateSpace(), state, positions.data());
        ompl_mgs::DifferentialIK ik(p.model, p.group, "panda_hand");
        return ik.controlledPose(positions.data());
    }

    /// A problem whose goal is the start of pandaWallProblem (hand out in front, over the table), with an
    /// optional box placed `behind` metres back along the hand's approach axis.
    PandaProblem problemWithBoxBehind(double behind)
    {
        PandaProblem p = roots_test::pandaWallProblem(false);
        if (behind > 0.0)
        {
            const Eigen::Isometry3d hand = handPose(p, p.start->get());
            ompl_mgs::CollisionWorld::Body box;
            box.objectId = "box";
            box.description = "box";
            box.geometry = std::make_shared<fcl::Boxd>(0.06, 0.06, 0.06);
            // The box's centre 3 cm beyond `behind`, so its near face is `behind` back from the hand frame.
            box.pose.translation() = hand.translation() - hand.linear().col(2) * (behind + 0.03);
            std::vector<ompl_mgs::CollisionWorld::Body> bodies{box};
            p.world = std::make_shared<ompl_mgs::CollisionWorld>(std::move(bodies));
            p.checker = std::make_shared<ompl_mgs::RobotValidityChecker>(p.si, p.model, p.group, p.world,
                                                                         p.startPositions);
            p.si->setStateValidityChecker(p.checker);
            p.si->setup();
        }
        return p;
    }

    std::vector<ob::ScopedState<>> select(ompl_mgs::RetreatRootSelector& selector, const PandaProblem& p,
                                          std::size_t maxRoots,
                                          const ob::PlannerTerminationCondition* ptc = nullptr)
    {
        // The goal is the problem's start pose; the anchor's start is the other arm pose.
        ompl_mgs::RootRequest request{p.si, p.goal->get(), {p.start->get()}, nullptr, maxRoots, ptc};
        return selector.selectRoots(request);
    }
}  // namespace

TEST_CASE("RetreatRootSelector: the goal, then its hand drawn straight back along the approach axis",
          "[roots][retreat]")
{
    const PandaProblem p = problemWithBoxBehind(0.0);
    ompl_mgs::RetreatRootSelector selector(p.model, p.group, mappingOf(p), {}, "panda_hand");
    CHECK(selector.name() == "retreat");
    const auto roots = select(selector, p, 9);
    REQUIRE(roots.size() == 2);
    CHECK(roots[0] == *p.start);  // the goal state itself comes first

    const Eigen::Isometry3d goal = handPose(p, p.start->get());
    const Eigen::Isometry3d out = handPose(p, roots[1].get());
    REQUIRE(selector.records().size() == 1);
    const ompl_mgs::RetreatRecord& record = selector.records().front();
    CHECK(!record.fromStart);
    CHECK((record.direction + goal.linear().col(2)).norm() < 1e-12);  // back along -z of the hand
    CHECK(record.used >= selector.settings().minimumDistance);
    CHECK(record.used <= record.reached + 1e-12);
    // Where the record says, on the line, with the goal's orientation (IK tolerances: 3 mm, 0.03 rad).
    const Eigen::Vector3d expected = goal.translation() + record.direction * record.used;
    CHECK((out.translation() - expected).norm() < 4e-3);
    CHECK(Eigen::AngleAxisd(goal.linear().transpose() * out.linear()).angle() < 0.04);
    // Valid, and so is the straight motion a merge through it checks.
    CHECK(p.si->isValid(roots[1].get()));
    CHECK(p.si->checkMotion(p.start->get(), roots[1].get()));

    SECTION("deterministic")
    {
        ompl_mgs::RetreatRootSelector again(p.model, p.group, mappingOf(p), {}, "panda_hand");
        const auto second = select(again, p, 9);
        REQUIRE(second.size() == 2);
        CHECK(second[1] == roots[1]);
    }
}

TEST_CASE("RetreatRootSelector: an obstacle behind the hand ends the walk before it", "[roots][retreat]")
{
    // 0.3 m above the hand frame: the wrist above the hand reaches the box first.
    const PandaProblem p = problemWithBoxBehind(0.3);
    REQUIRE(p.si->isValid(p.start->get()));
    ompl_mgs::RetreatRootSelector selector(p.model, p.group, mappingOf(p), {}, "panda_hand");
    const auto roots = select(selector, p, 9);
    REQUIRE(selector.records().size() == 1);
    const ompl_mgs::RetreatRecord& record = selector.records().front();
    CHECK(record.reached < 0.3);
    CHECK(record.reached >= selector.settings().minimumDistance);
    REQUIRE(roots.size() == 2);
    CHECK(p.si->isValid(roots[1].get()));
    CHECK(p.si->checkMotion(p.start->get(), roots[1].get()));

    SECTION("a walk shorter than minimumDistance gives no root")
    {
        ompl_mgs::RetreatRootSettings settings;
        settings.minimumDistance = record.reached + 0.01;
        ompl_mgs::RetreatRootSelector strict(p.model, p.group, mappingOf(p), settings, "panda_hand");
        const auto only = select(strict, p, 9);
        REQUIRE(only.size() == 1);
        CHECK(only[0] == *p.start);
        CHECK(strict.records().front().used == 0.0);
    }
}

TEST_CASE("RetreatRootSelector: budget, termination, world axes and start walks", "[roots][retreat]")
{
    const PandaProblem p = problemWithBoxBehind(0.0);
    SECTION("a budget of one root: the goal only, no walk")
    {
        ompl_mgs::RetreatRootSelector selector(p.model, p.group, mappingOf(p), {}, "panda_hand");
        const auto roots = select(selector, p, 1);
        REQUIRE(roots.size() == 1);
        CHECK(roots[0] == *p.start);
        CHECK(selector.records().empty());
    }
    SECTION("a fired termination condition: the goal only")
    {
        ompl_mgs::RetreatRootSelector selector(p.model, p.group, mappingOf(p), {}, "panda_hand");
        const ob::PlannerTerminationCondition stop([] { return true; });
        const auto roots = select(selector, p, 9, &stop);
        REQUIRE(roots.size() == 1);
        CHECK(selector.lastStats().stopped);
    }
    SECTION("world axes and the start add walks, within the budget")
    {
        ompl_mgs::RetreatRootSettings settings;
        settings.worldAxes = true;
        settings.fromStart = true;
        settings.distance = 0.1;
        ompl_mgs::RetreatRootSelector selector(p.model, p.group, mappingOf(p), settings, "panda_hand");
        const auto roots = select(selector, p, 64);
        CHECK(selector.records().size() >= 7);  // the approach axis and the world axes not along it, twice
        CHECK(std::any_of(selector.records().begin(), selector.records().end(),
                          [](const ompl_mgs::RetreatRecord& r) { return r.fromStart; }));
        CHECK(roots.size() >= 2);
        for (const auto& root : roots)
            CHECK(p.si->isValid(root.get()));
        const auto capped = select(selector, p, 3);
        CHECK(capped.size() <= 3);
    }
}

TEST_CASE("RetreatRootSelector: bad settings name the field", "[roots][retreat]")
{
    const PandaProblem p = problemWithBoxBehind(0.0);
    const auto make = [&](const ompl_mgs::RetreatRootSettings& settings)
    {
        ompl_mgs::RetreatRootSelector(p.model, p.group, mappingOf(p), settings, "panda_hand");
    };
    ompl_mgs::RetreatRootSettings s;
    s.step = 0.0;
    CHECK_THROWS_WITH(make(s), Catch::Contains("step"));
    s = {};
    s.distance = 0.001;
    CHECK_THROWS_WITH(make(s), Catch::Contains("distance"));
    s = {};
    s.minimumDistance = -1.0;
    CHECK_THROWS_WITH(make(s), Catch::Contains("minimumDistance"));
    s = {};
    s.approachAxis = Eigen::Vector3d::Zero();
    CHECK_THROWS_WITH(make(s), Catch::Contains("approachAxis"));
    CHECK_THROWS_AS(ompl_mgs::RetreatRootSelector(p.model, p.group, mappingOf(p), {}, "no_such_link"),
                    ompl_mgs::InputError);
}
