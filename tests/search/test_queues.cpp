// FocalQueue and OpenList: ordering, tie-breaking and the exact FOCAL invariant under rising and falling
// f_min.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/FocalQueue.h>
#include <ompl_mgs/search/OpenList.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <random>
#include <set>
#include <vector>

using namespace ompl_mgs;

TEST_CASE("OpenList pops by key, then insertion order, and re-keys on push", "[search][open]")
{
    OpenList open;
    open.push(5, 3.0);
    open.push(2, 1.0);
    open.push(9, 3.0);
    open.push(7, 1.0);
    open.push(5, 0.5);  // moved to the front
    REQUIRE(open.size() == 4);
    CHECK(open.key(5) == 0.5);
    CHECK(open.pop() == 5);
    CHECK(open.pop() == 2);  // key 1, inserted before 7
    CHECK(open.pop() == 7);
    open.remove(9);
    CHECK(open.empty());
    CHECK_FALSE(open.contains(9));
}

TEST_CASE("FocalQueue on a hand-made sequence", "[search][focal]")
{
    FocalQueue q(2.0);
    q.push(0, 10.0, 5.0);
    q.push(1, 15.0, 1.0);
    q.push(2, 25.0, 0.0);  // f > 2 * 10: waits outside FOCAL
    CHECK(q.focalSize() == 2);
    CHECK_FALSE(q.inFocal(2));
    CHECK(q.top() == 1);
    // A merge inserts a state with f = 6: the bound falls to 12, state 1 (f = 15) must leave FOCAL.
    q.push(3, 6.0, 9.0);
    CHECK(q.bound() == 12.0);
    CHECK(q.inFocal(0));
    CHECK_FALSE(q.inFocal(1));
    CHECK(q.top() == 0);
    CHECK(q.invariantHolds());
    CHECK(q.pop() == 0);
    CHECK(q.pop() == 3);  // f_min rises to 15: bound 30, states 1 and 2 enter
    CHECK(q.bound() == 30.0);
    CHECK(q.focalSize() == 2);
    CHECK(q.pop() == 2);
    CHECK(q.pop() == 1);
    CHECK(q.empty());
    CHECK_THROWS_AS(q.setEpsilon(0.5), InputError);
}

namespace
{
    /// Random pushes, updates, removals and pops on q against a brute-force model: each pop must be a
    /// smallest focal key, of the order whose turn it is, among {f <= eps f_min}; FOCAL stays exact
    /// throughout. A one-order queue is pushed through the single-key overload.
    void checkAgainstModel(FocalQueue& q, std::mt19937& rng, int steps, NodeId ids)
    {
        const std::size_t orders = q.orders();
        const double eps = q.epsilon();
        std::map<NodeId, std::pair<double, std::vector<double>>> model;  // id -> (f, focal keys)
        std::size_t turn = 0;
        for (int step = 0; step < steps; ++step)
        {
            const unsigned op = rng() % 10;
            const NodeId id = rng() % ids;
            if (op < 5)
            {
                // Small f values now and then: f_min falls, as after a merge.
                const double f = (rng() % 8 == 0) ? (rng() % 20) * 0.5 : 10.0 + (rng() % 400) * 0.25;
                std::vector<double> keys(orders);
                for (double& k : keys)
                    k = (rng() % 50) * 1.0;
                if (orders == 1)
                    q.push(id, f, keys[0]);
                else
                    q.push(id, f, keys.data());
                model[id] = {f, keys};
            }
            else if (op < 7)
            {
                q.remove(id);
                model.erase(id);
            }
            else if (!model.empty())
            {
                double fmin = 1e300;
                for (const auto& [n, v] : model)
                    fmin = std::min(fmin, v.first);
                double bestKey = 1e300;
                for (const auto& [n, v] : model)
                    if (v.first <= eps * fmin)
                        bestKey = std::min(bestKey, v.second[turn]);
                const NodeId popped = q.pop();
                REQUIRE(model.count(popped) == 1);
                CHECK(model[popped].first <= eps * fmin);
                CHECK(model[popped].second[turn] == bestKey);
                model.erase(popped);
                turn = (turn + 1) % orders;
            }
            REQUIRE(q.invariantHolds());
            REQUIRE(q.size() == model.size());
        }
    }
}  // namespace

TEST_CASE("FocalQueue keeps FOCAL exact under random pushes, updates, removals and pops", "[search][focal]")
{
    for (std::uint32_t seed = 1; seed <= 20; ++seed)
    {
        std::mt19937 rng(seed);
        FocalQueue q(1.0 + (seed % 4) * 0.5);
        checkAgainstModel(q, rng, 2000, 200);
        q.setEpsilon(1.0);
        CHECK(q.invariantHolds());
    }
}

TEST_CASE("FocalQueue breaks ties by insertion order", "[search][focal]")
{
    FocalQueue q(1.0);
    for (NodeId id = 10; id > 0; --id)
        q.push(id, 4.0, 7.0);
    for (NodeId id = 10; id > 0; --id)
        CHECK(q.pop() == id);
}

TEST_CASE("FocalQueue with several orders pops the best of each order in turn, within the bound",
          "[search][focal]")
{
    // Hand-made: order 0 prefers state 1, order 1 prefers state 2; state 3 is outside FOCAL for both.
    {
        FocalQueue q(2.0, 2);
        const double k0[] = {1.0, 9.0};
        const double k1[] = {8.0, 0.5};
        const double k2[] = {0.0, 0.0};
        q.push(1, 10.0, k0);
        q.push(2, 12.0, k1);
        q.push(3, 25.0, k2);  // f > 2 * 10
        CHECK(q.orders() == 2);
        CHECK(q.top() == 1);
        CHECK(q.pop() == 1);  // order 0's turn
        CHECK(q.top() == 2);  // order 1's turn (f_min 12: bound 24, 3 still out)
        CHECK(q.pop() == 2);
        CHECK(q.pop() == 3);
        CHECK(q.empty());
        CHECK_THROWS_AS(FocalQueue(1.0, 0), InputError);
        CHECK_THROWS_AS(FocalQueue(1.0, FocalQueue::MAX_ORDERS + 1), InputError);
    }
    // Random: each pop is a smallest key of the order whose turn it is, among {f <= eps f_min}.
    for (std::uint32_t seed = 1; seed <= 10; ++seed)
    {
        std::mt19937 rng(seed);
        FocalQueue q(1.0 + (seed % 3) * 0.75, 2 + seed % 3);
        checkAgainstModel(q, rng, 1500, 150);
    }
}
