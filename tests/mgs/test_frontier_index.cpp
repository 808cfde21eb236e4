// FrontierIndex and MgsStateMetric: exact nearest frontier state under the wrapping metric, checked against
// a brute-force scan on random insert/remove sequences, plus hand-made cases.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/detail/FrontierIndex.h>
#include <ompl_mgs/mgs/detail/MgsStateMetric.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>

using ompl_mgs::FrontierIndex;
using ompl_mgs::MgsStateMetric;

namespace
{
    FrontierIndex::Nearest bruteForce(const MgsStateMetric& metric,
                                      const std::map<FrontierIndex::Key, std::vector<double>>& live,
                                      const double* q, double maxDistance)
    {
        FrontierIndex::Nearest best;
        double bestSq = maxDistance * maxDistance;
        for (const auto& [key, v] : live)  // ascending keys: the first of equals wins
        {
            const double d = metric.squaredDistance(q, v.data());
            if (d < bestSq || (d == bestSq && !best.found()))
            {
                bestSq = d;
                best.key = key;
                best.distance = std::sqrt(d);
            }
        }
        return best;
    }

    void randomSequence(const MgsStateMetric& metric, unsigned seed, bool onLattice)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> value(-M_PI, M_PI);
        std::uniform_int_distribution<int> cell(-6, 6);
        const std::size_t dim = metric.dimension();
        FrontierIndex index(metric);
        std::map<FrontierIndex::Key, std::vector<double>> live;
        std::map<FrontierIndex::Key, FrontierIndex::Slot> slots;
        FrontierIndex::Key nextKey = 0;
        auto draw = [&]()
        {
            std::vector<double> v(dim);
            for (double& x : v)
                x = onLattice ? 0.5 * cell(rng) : value(rng);  // lattice values make many exact ties
            return v;
        };
        for (int step = 0; step < 3000; ++step)
        {
            const int action = static_cast<int>(rng() % 10);
            if (action < 5 || live.empty())
            {
                auto v = draw();
                slots[nextKey] = index.insert(nextKey, v.data());
                live[nextKey] = v;
                ++nextKey;
            }
            else if (action < 8)
            {
                auto it = live.begin();
                std::advance(it, static_cast<long>(rng() % live.size()));
                index.remove(slots.at(it->first));
                slots.erase(it->first);
                live.erase(it);
            }
            else
            {
                auto q = draw();
                const double radius = (rng() % 3 == 0) ? 1.0 : std::numeric_limits<double>::infinity();
                const auto expected = bruteForce(metric, live, q.data(), radius);
                const auto got = index.nearest(q.data(), radius);
                REQUIRE(got.found() == expected.found());
                if (expected.found())
                {
                    REQUIRE(got.key == expected.key);
                    REQUIRE(got.distance == Approx(expected.distance).margin(1e-12));
                    REQUIRE(index.key(got.slot) == got.key);
                }
            }
            REQUIRE(index.size() == live.size());
        }
        // Dead slots must have been compacted away at least once in 3000 steps.
        CHECK(index.rebuilds() > 0);
    }
}  // namespace

TEST_CASE("MgsStateMetric wraps periodic values the short way", "[frontier]")
{
    MgsStateMetric metric({1.0, 2.0}, {2.0 * M_PI, 0.0});
    const double a[] = {3.0, 1.0};
    const double b[] = {-3.0, 1.0};
    REQUIRE(metric.distance(a, b) == Approx(2.0 * M_PI - 6.0));  // across +-pi, not 6
    const double c[] = {3.0, 2.5};
    REQUIRE(metric.distance(a, c) == Approx(3.0));  // weight 2 on the plain value
    REQUIRE(metric.embeddedDimension() == 3);
    // The embedding never lengthens a distance.
    double ea[3], eb[3];
    metric.embed(a, ea);
    metric.embed(b, eb);
    const double chord = std::sqrt((ea[0] - eb[0]) * (ea[0] - eb[0]) + (ea[1] - eb[1]) * (ea[1] - eb[1]) +
                                   (ea[2] - eb[2]) * (ea[2] - eb[2]));
    REQUIRE(chord < metric.distance(a, b));
}

TEST_CASE("MgsStateMetric from OMPL spaces marks SO2 values periodic", "[frontier]")
{
    auto se2 = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(-1.0);
    bounds.setHigh(1.0);
    se2->setBounds(bounds);
    REQUIRE_THROWS_AS(MgsStateMetric::fromStateSpace(*se2), ompl_mgs::InputError);  // not set up yet
    se2->setup();
    const auto m = MgsStateMetric::fromStateSpace(*se2);
    REQUIRE(m.dimension() == 3);
    CHECK_FALSE(m.isPeriodic(0));
    CHECK_FALSE(m.isPeriodic(1));
    CHECK(m.isPeriodic(2));
    ompl::base::RealVectorStateSpace r4(4);
    r4.setBounds(0.0, 1.0);
    r4.setup();
    const auto r = MgsStateMetric::fromStateSpace(r4);
    REQUIRE(r.dimension() == 4);
    CHECK(r.embeddedDimension() == 4);
}

TEST_CASE("MgsStateMetric rejects bad weights", "[frontier]")
{
    REQUIRE_THROWS_AS(MgsStateMetric({1.0}, {0.0, 0.0}), ompl_mgs::InputError);
    REQUIRE_THROWS_AS(MgsStateMetric({0.0}, {0.0}), ompl_mgs::InputError);
    REQUIRE_THROWS_AS(MgsStateMetric({1.0}, {-1.0}), ompl_mgs::InputError);
}

TEST_CASE("FrontierIndex hand-made nearest, radius and removal", "[frontier]")
{
    MgsStateMetric metric({1.0, 1.0}, {0.0, 2.0 * M_PI});
    FrontierIndex index(metric);
    const double p0[] = {0.0, 3.1};
    const double p1[] = {0.5, 0.0};
    const double p2[] = {0.0, -3.1};  // the same distance as p0 from a query at angle pi
    const auto s0 = index.insert(10, p0);
    index.insert(20, p1);
    index.insert(5, p2);
    const double q[] = {0.0, M_PI};
    auto n = index.nearest(q);
    REQUIRE(n.found());
    CHECK(n.key == 10);  // 0.0416 away; p2 is 0.0416 + ... across the wrap: check exact values below
    CHECK(n.distance == Approx(M_PI - 3.1));
    const double q2[] = {0.0, -M_PI + 0.001};
    n = index.nearest(q2);
    CHECK(n.key == 5);  // p2 via the short way; p0 across +-pi is farther by 0.002
    n = index.nearest(q2, 0.01);
    CHECK_FALSE(n.found());
    index.remove(s0);
    n = index.nearest(q);
    CHECK(n.key == 5);
    REQUIRE_THROWS_AS(index.remove(s0), ompl_mgs::InputError);
    index.clear();
    CHECK(index.empty());
    CHECK_FALSE(index.nearest(q).found());
}

TEST_CASE("FrontierIndex ties go to the smaller key", "[frontier]")
{
    MgsStateMetric metric({1.0, 1.0}, {0.0, 0.0});
    FrontierIndex index(metric);
    const double a[] = {1.0, 0.0};
    const double b[] = {-1.0, 0.0};
    const double c[] = {0.0, 1.0};
    index.insert(7, a);
    index.insert(3, b);
    index.insert(9, c);
    const double q[] = {0.0, 0.0};
    CHECK(index.nearest(q).key == 3);
    CHECK(index.nearest(q, 1.0).key == 3);  // the radius is inclusive
}

TEST_CASE("FrontierIndex equals brute force on random sequences", "[frontier]")
{
    SECTION("plain 3D")
    {
        MgsStateMetric metric({1.0, 1.0, 1.0}, {0.0, 0.0, 0.0});
        for (unsigned seed = 1; seed <= 3; ++seed)
            randomSequence(metric, seed, false);
    }
    SECTION("mixed 7D with two periodic values, lattice ties")
    {
        MgsStateMetric metric({1.0, 0.5, 1.0, 2.0, 1.0, 1.0, 1.0},
                              {0.0, 2.0 * M_PI, 0.0, 0.0, 2.0 * M_PI, 0.0, 0.0});
        for (unsigned seed = 11; seed <= 13; ++seed)
            randomSequence(metric, seed, true);
    }
    SECTION("all periodic 2D")
    {
        MgsStateMetric metric({1.0, 1.0}, {2.0 * M_PI, 2.0 * M_PI});
        randomSequence(metric, 21, false);
        randomSequence(metric, 22, true);
    }
}

TEST_CASE("nearestOverFrontiers takes the nearest of several, skipping null and empty", "[frontier]")
{
    MgsStateMetric metric({1.0}, {0.0});
    FrontierIndex a(metric), b(metric), empty(metric);
    const double x1[] = {1.0}, x2[] = {-0.5}, x3[] = {0.5};
    a.insert(1, x1);
    b.insert(2, x2);
    b.insert(4, x3);
    const double q[] = {0.0};
    std::size_t which = 99;
    auto n = ompl_mgs::nearestOverFrontiers({&a, nullptr, &empty, &b}, q, 10.0, which);
    REQUIRE(n.found());
    CHECK(n.key == 2);  // 2 and 4 tie at 0.5: the smaller key
    CHECK(which == 3);
    n = ompl_mgs::nearestOverFrontiers({&a, &empty}, q, 0.9, which);
    CHECK_FALSE(n.found());
    CHECK(which == 2);
}

TEST_CASE("A bound through a live state of any frontier changes no answer of nearestOverFrontiers",
          "[frontier]")
{
    // What MGS's connect keys rely on when they start from the last nearest state: same key, distance and
    // frontier as the unbounded query, exact ties (lattice values) included.
    MgsStateMetric metric({1.0, 1.0, 1.0}, {0.0, 2.0 * M_PI, 0.0});
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> cell(-4, 4);
    std::vector<FrontierIndex> frontiers;
    std::vector<std::vector<std::vector<double>>> points(3);
    for (int f = 0; f < 3; ++f)
        frontiers.emplace_back(metric);
    FrontierIndex::Key key = 0;
    for (int f = 0; f < 3; ++f)
        for (int i = 0; i < 200; ++i)
        {
            std::vector<double> v{0.25 * cell(rng), 0.25 * cell(rng) + f, 0.25 * cell(rng)};
            frontiers[static_cast<std::size_t>(f)].insert(key++, v.data());
            points[static_cast<std::size_t>(f)].push_back(v);
        }
    const std::vector<const FrontierIndex*> all{&frontiers[0], &frontiers[1], &frontiers[2]};
    for (int trial = 0; trial < 500; ++trial)
    {
        const double q[] = {0.25 * cell(rng) + 0.1 * (trial % 2), 0.25 * cell(rng), 0.25 * cell(rng)};
        const auto& through = points[rng() % 3][rng() % 200];
        std::size_t whichFree = 0, whichBounded = 0;
        const auto free =
            ompl_mgs::nearestOverFrontiers(all, q, std::numeric_limits<double>::infinity(), whichFree);
        const auto bounded = ompl_mgs::nearestOverFrontiers(
            all, q, ompl_mgs::boundThrough(metric.distance(q, through.data())), whichBounded);
        REQUIRE(bounded.found());
        CHECK(bounded.key == free.key);
        CHECK(bounded.distance == free.distance);
        CHECK(whichBounded == whichFree);
    }
}
