// Lattice over OMPL spaces: axes and default steps, coordinates, wrap-around, primitives, adaptive rule,
// sampler.

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/AdaptivePrimitiveRule.h>
#include <ompl_mgs/lattice/EdgeCostKind.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/LatticeStateSampler.h>
#include <ompl_mgs/lattice/PrimitiveSet.h>

#include <catch2/catch.hpp>
#include <cmath>

namespace ob = ompl::base;
using namespace ompl_mgs;

namespace
{
    constexpr double PI = 3.14159265358979323846;
    constexpr double DEG = PI / 180.0;

    // A mobile manipulator: x-y-theta base (SE2) and a 2-joint arm (SO2 + a prismatic joint as RealVector).
    ob::SpaceInformationPtr baseAndArm()
    {
        auto base = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds b(2);
        b.setLow(-2.0);
        b.setHigh(2.0);
        base->setBounds(b);
        auto lift = std::make_shared<ob::RealVectorStateSpace>(1);
        lift->setBounds(0.0, 0.5);
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(base, 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        space->addSubspace(lift, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State*) { return true; });
        si->setup();
        return si;
    }

    ob::State* stateOf(const ob::SpaceInformationPtr& si, std::vector<double> v)
    {
        ob::State* s = si->allocState();
        si->getStateSpace()->copyFromReals(s, v);
        return s;
    }
}  // namespace

TEST_CASE("axes and default steps come from the subspace types and bounds", "[lattice]")
{
    auto si = baseAndArm();
    Lattice lattice(si);
    REQUIRE(lattice.dimension() == 5);  // x, y, theta, joint, lift
    CHECK_FALSE(lattice.axis(0).angular);
    CHECK(lattice.axis(0).step == 0.01);
    CHECK(lattice.axis(2).angular);
    CHECK(lattice.axis(2).period == 360);
    CHECK(lattice.axis(2).step == Approx(DEG).epsilon(1e-15));
    CHECK(lattice.axis(3).angular);
    CHECK(lattice.axis(4).low == 0.0);
    CHECK(lattice.axis(4).high == 0.5);

    lattice.setSteps({0.05, 0.05, 7 * DEG, 2.5 * DEG, 0.0});
    CHECK(lattice.axis(0).step == 0.05);
    CHECK(lattice.axis(2).period == 51);  // 360 / 7 rounded: the step must divide a full turn
    CHECK(lattice.axis(2).step == Approx(2 * PI / 51));
    CHECK(lattice.axis(3).period == 144);
    CHECK(lattice.axis(4).step == 0.01);  // 0 keeps the default
    CHECK_THROWS_AS(lattice.setSteps({0.1, 0.2}), InputError);
}

TEST_CASE("spaces without a lattice representation are rejected, naming the subspace", "[lattice]")
{
    auto space = std::make_shared<ob::CompoundStateSpace>();
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    space->addSubspace(std::make_shared<ob::SO3StateSpace>(), 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    try
    {
        Lattice lattice(si);
        FAIL("SO3 accepted");
    }
    catch (const InputError& e)
    {
        CHECK_THAT(e.where(), Catch::Contains("SO3"));
    }
}

TEST_CASE("other spaces of plain reals become unbounded linear axes", "[lattice]")
{
    auto time = std::make_shared<ob::TimeStateSpace>();
    time->setBounds(0.0, 10.0);
    auto space = std::make_shared<ob::CompoundStateSpace>();
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    space->addSubspace(time, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    Lattice lattice(si);
    REQUIRE(lattice.dimension() == 2);
    CHECK(lattice.axis(0).angular);
    CHECK_FALSE(lattice.axis(1).angular);
    CHECK(std::isinf(lattice.axis(1).high));
    ob::State* origin = stateOf(si, {0.0, 2.0});
    lattice.setOrigin(origin);
    CHECK(lattice.axis(1).maxCoord == (1 << 29));
    const LatticeCoord c[2] = {0, 0};
    LatticeCoord d[2];
    const int up[2] = {0, 300};
    REQUIRE(lattice.applyDelta(c, up, d));
    double v[2];
    lattice.coordsToValues(d, v);
    CHECK(v[1] == Approx(5.0));
    si->freeState(origin);
}

TEST_CASE("the origin is the start: coordinates are integers around it, values computed from them",
          "[lattice]")
{
    auto si = baseAndArm();
    Lattice lattice(si);
    ob::State* start = stateOf(si, {0.123, -1.0, 179.5 * DEG, -0.25, 0.1});
    lattice.setOrigin(start);
    std::vector<double> v(5), back(5);
    std::vector<LatticeCoord> c(5), d(5);
    lattice.readValues(start, v.data());
    lattice.nearestCoords(v.data(), c.data());
    CHECK(c == std::vector<LatticeCoord>{0, 0, 0, 0, 0});
    CHECK(lattice.isLatticePoint(v.data(), c.data()));
    lattice.coordsToValues(c.data(), back.data());
    CHECK(back == v);  // the start lies exactly on the lattice

    // One step on theta from 179.5 degrees wraps to -179.5 degrees; 360 steps come back to 0.
    const int plusOne[5] = {0, 0, 1, 0, 0};
    REQUIRE(lattice.applyDelta(c.data(), plusOne, d.data()));
    lattice.coordsToValues(d.data(), back.data());
    CHECK(back[2] == Approx(-179.5 * DEG).epsilon(1e-12));
    const int minusOne[5] = {0, 0, -1, 0, 0};
    REQUIRE(lattice.applyDelta(c.data(), minusOne, d.data()));
    CHECK(d[2] == 359);
    // Linear axes stop at the bounds: x from 0.123 can go down 212 steps of 1 cm, not 213.
    CHECK(lattice.axis(0).minCoord == -212);
    CHECK(lattice.axis(0).maxCoord == 187);
    const int down[5] = {-213, 0, 0, 0, 0};
    CHECK_FALSE(lattice.applyDelta(c.data(), down, d.data()));
    const int down2[5] = {-212, 0, 0, 0, 0};
    CHECK(lattice.applyDelta(c.data(), down2, d.data()));
    lattice.coordsToValues(d.data(), back.data());
    CHECK(back[0] >= -2.0);

    // Hashing uses the integers: a value drifted by 1e-12 maps to the same point.
    std::vector<double> drift = v;
    drift[0] += 0.05 + 1e-12;
    drift[4] -= 1e-13;
    lattice.nearestCoords(drift.data(), d.data());
    CHECK(d == std::vector<LatticeCoord>{5, 0, 0, 0, 0});
    CHECK(lattice.isLatticePoint(drift.data(), d.data()));

    // Joint-space distance takes angles the short way.
    std::vector<double> a = v, b = v;
    a[2] = 170 * DEG;
    b[2] = -170 * DEG;
    CHECK(lattice.distance(a.data(), b.data()) == Approx(20 * DEG));
    si->freeState(start);
}

TEST_CASE("single-joint primitives move every joint, long and short", "[lattice][primitives]")
{
    auto si = baseAndArm();
    Lattice lattice(si);
    const auto prims = lattice.singleJointPrimitives(7, 4);
    REQUIRE(prims.size() == 5 * 4);
    std::vector<int> movedLong(5, 0), movedShort(5, 0);
    for (const auto& p : prims)
    {
        int nonZero = 0;
        for (int i = 0; i < 5; ++i)
            if (p.delta[i] != 0)
            {
                ++nonZero;
                (p.isShort ? movedShort : movedLong)[i] += 1;
                CHECK(std::abs(p.delta[i]) == (p.isShort ? 4 : 7));
            }
        CHECK(nonZero == 1);
    }
    CHECK(movedLong == std::vector<int>(5, 2));
    CHECK(movedShort == std::vector<int>(5, 2));
    CHECK(lattice.singleJointPrimitives(7, 0).size() == 10);

    const PrimitiveSet uniform(lattice, prims, EdgeCostKind::Uniform);
    const PrimitiveSet length(lattice, prims, EdgeCostKind::Length);
    CHECK(uniform.cost(0) == 1.0);
    CHECK(length.cost(0) == Approx(0.07));  // 7 steps of 1 cm on x
    CHECK(length.costPerLength() == Approx(1.0));
    // Uniform: the heuristic is divided by the longest primitive (7 degrees > 7 cm).
    CHECK(uniform.longestLength() == Approx(7 * DEG));
    CHECK(uniform.costPerLength() == Approx(1.0 / (7 * DEG)));
    CHECK(uniform.hasShort());

    MotionPrimitive bad;
    bad.delta = {1, 0};
    CHECK_THROWS_AS(PrimitiveSet(lattice, {bad}, EdgeCostKind::Length), InputError);
    bad.delta = {0, 0, 0, 0, 0};
    CHECK_THROWS_AS(PrimitiveSet(lattice, {bad}, EdgeCostKind::Length), InputError);
    bad.delta = {0, 0, 180, 0, 0};  // half a turn: the interpolation direction would be ambiguous
    CHECK_THROWS_AS(PrimitiveSet(lattice, {bad}, EdgeCostKind::Length), InputError);
    CHECK(parseEdgeCostKind("Uniform", "x") == EdgeCostKind::Uniform);
    CHECK_THROWS_AS(parseEdgeCostKind("manhattan", "x"), InputError);
}

TEST_CASE("the adaptive rule switches short primitives on near the start and the goals",
          "[lattice][primitives]")
{
    auto si = baseAndArm();
    Lattice lattice(si);
    ob::State* start = stateOf(si, {0, 0, 0, 0, 0.2});
    lattice.setOrigin(start);
    AdaptivePrimitiveRule rule(&lattice, 0.1);
    std::vector<double> v(5);
    lattice.readValues(start, v.data());
    rule.addAnchor(start, v.data());
    CHECK(rule.useShort(start, v.data()));
    std::vector<double> w = v;
    w[0] = 0.09;
    CHECK(rule.useShort(nullptr, w.data()));
    w[0] = 0.11;
    CHECK_FALSE(rule.useShort(nullptr, w.data()));

    // Task space: a provider reporting x as the end-effector position.
    struct XProvider : TaskSpaceProvider
    {
        void endEffectorPosition(const ob::State* s, double xyz[3]) const override
        {
            xyz[0] = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0)->getX();
            xyz[1] = xyz[2] = 0.0;
        }
    };
    AdaptivePrimitiveRule task(&lattice, 0.5, std::make_shared<XProvider>());
    task.addAnchor(start, v.data());
    ob::State* near = stateOf(si, {0.4, 1.5, 1.0, 1.0, 0.0});
    ob::State* far = stateOf(si, {0.6, 0, 0, 0, 0.2});
    CHECK(task.inTaskSpace());
    CHECK(task.useShort(near, nullptr));
    CHECK_FALSE(task.useShort(far, nullptr));
    si->freeState(start);
    si->freeState(near);
    si->freeState(far);
}

TEST_CASE("the lattice state sampler draws lattice points inside the bounds", "[lattice][sampler]")
{
    auto si = baseAndArm();
    auto lattice = std::make_shared<Lattice>(si);
    lattice->setSteps({0.1, 0.1, 10 * DEG, 10 * DEG, 0.05});
    ob::State* origin = stateOf(si, {0.03, 0.0, 0.0, 0.0, 0.0});
    lattice->setOrigin(origin);
    si->getStateSpace()->setStateSamplerAllocator(latticeStateSamplerAllocator(lattice));
    auto sampler = si->allocStateSampler();
    ob::State* s = si->allocState();
    std::vector<double> v(5);
    std::vector<LatticeCoord> c(5);
    for (int i = 0; i < 500; ++i)
    {
        if (i % 2 == 0)
            sampler->sampleUniform(s);
        else
            sampler->sampleUniformNear(s, origin, 0.25);
        REQUIRE(si->satisfiesBounds(s));
        lattice->readValues(s, v.data());
        lattice->nearestCoords(v.data(), c.data());
        CHECK(lattice->isLatticePoint(v.data(), c.data()));
        if (i % 2 == 1)
        {
            CHECK(std::abs(c[0]) <= 2);
            CHECK(std::abs(c[4]) <= 5);
        }
    }
    sampler->sampleGaussian(s, origin, 0.01);
    lattice->readValues(s, v.data());
    lattice->nearestCoords(v.data(), c.data());
    CHECK(lattice->isLatticePoint(v.data(), c.data()));
    si->freeState(s);
    si->freeState(origin);
}
