// MGS on spaces with wrapping values (SO2 inside a compound space) and with a region goal.
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>

#include <catch2/catch.hpp>
#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mgs::MGS;

namespace
{
    // x in [0, 1], theta in SO2; a band 0.4 < x < 0.6 is blocked unless theta is near pi (the wrap point),
    // so a solution must cross theta = +-pi.
    ob::SpaceInformationPtr bandSpace()
    {
        auto x = std::make_shared<ob::RealVectorStateSpace>(1);
        x->setBounds(0.0, 1.0);
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(x, 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            [](const ob::State* s)
            {
                const auto* c = s->as<ob::CompoundState>();
                const double xv = c->as<ob::RealVectorStateSpace::StateType>(0)->values[0];
                const double th = c->as<ob::SO2StateSpace::StateType>(1)->value;
                return !(xv > 0.4 && xv < 0.6) || std::fabs(th) > 2.8;
            });
        si->setStateValidityCheckingResolution(0.005);
        si->setup();
        return si;
    }

    ob::ScopedState<> state(const ob::SpaceInformationPtr& si, double x, double theta)
    {
        ob::ScopedState<> s(si->getStateSpace());
        s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = x;
        s->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value = theta;
        return s;
    }

    class RightSide : public ob::GoalRegion
    {
      public:
        explicit RightSide(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si)
        {
            setThreshold(1e-9);
        }  // OMPL tests d < threshold
        double distanceGoal(const ob::State* s) const override
        {
            const double xv =
                s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values[0];
            return std::max(0.0, 0.9 - xv);
        }
    };
}  // namespace

TEST_CASE("MGS crosses the SO2 wrap to an exact goal", "[mgs][spaces]")
{
    const auto si = bandSpace();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(state(si, 0.1, 2.5), state(si, 0.9, -2.5), 1e-9);
    for (unsigned int m : {1u, 2u})
    {
        pdef->clearSolutionPaths();
        MGS mgs(si);
        mgs.setResolution("0.05,0.05");
        mgs.setShortSteps(0);
        mgs.setLongSteps(1);
        mgs.setEpsilon(2.0);
        mgs.setMaxSubgraphs(m);
        mgs.setProblemDefinition(pdef);
        mgs.setup();
        REQUIRE(mgs.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
        REQUIRE(si->distance(path->getState(path->getStateCount() - 1), state(si, 0.9, -2.5).get()) < 1e-12);
        bool crossed = false;
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
        {
            REQUIRE(si->checkMotion(path->getState(i - 1), path->getState(i)));
            const double a =
                path->getState(i - 1)->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
            const double b =
                path->getState(i)->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
            crossed = crossed || std::fabs(a - b) > M_PI;  // a step across +-pi
        }
        CHECK(crossed);
        // Joint-space path length 0.8 in x plus 2 * (pi - 2.5) in theta at least; far less than going round.
        CHECK(mgs.search()->solutionCost() < 0.8 + 2.0 * (M_PI - 2.5) + 1.0);
    }
}

TEST_CASE("MGS solves a region goal without goal states (no goal root)", "[mgs][spaces]")
{
    const auto si = bandSpace();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(state(si, 0.1, 3.0));
    pdef->setGoal(std::make_shared<RightSide>(si));
    MGS mgs(si);
    mgs.setResolution("0.05,0.05");
    mgs.setShortSteps(0);
    mgs.setLongSteps(1);
    mgs.setEpsilon(2.0);
    mgs.setProblemDefinition(pdef);
    mgs.setup();
    REQUIRE(mgs.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(mgs.rootsSelected() == 0);  // a region has no goal state to root a sub-graph at
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    CHECK(pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)));
}
