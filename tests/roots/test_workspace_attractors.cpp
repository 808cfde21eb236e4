// Algorithm 2 on hand-made grids: depths, backward attractors, forward rollout.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/WorkspaceAttractors.h>
#include <ompl_mgs/roots/WorkspaceDistanceField.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <string>

using ompl_mgs::OccupancyGrid2D;
using ompl_mgs::OccupancyGrid3D;
using ompl_mgs::WorkspaceAttractors;

namespace
{
    // A grid from text rows, top row = largest y; '#' occupied, '.' free. Unit cells from the origin.
    OccupancyGrid2D gridFromRows(const std::vector<std::string>& rows)
    {
        const int h = static_cast<int>(rows.size());
        const int w = static_cast<int>(rows[0].size());
        OccupancyGrid2D grid(Eigen::Vector2d::Zero(), Eigen::Vector2d(w, h), 1.0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                grid.setOccupied(grid.index({x, y}), rows[static_cast<std::size_t>(h - 1 - y)][x] == '#');
        return grid;
    }

    std::size_t at(const OccupancyGrid2D& g, int x, int y)
    {
        return g.index({x, y});
    }

    std::vector<std::size_t> cells(const OccupancyGrid2D& g, const std::vector<std::pair<int, int>>& xy)
    {
        std::vector<std::size_t> out;
        for (const auto& p : xy)
            out.push_back(at(g, p.first, p.second));
        return out;
    }

    std::string depthMap(const OccupancyGrid2D& g, const WorkspaceAttractors& a)
    {
        std::string s;
        for (int y = g.size().y() - 1; y >= 0; --y)
        {
            for (int x = 0; x < g.size().x(); ++x)
            {
                const int d = a.depth(at(g, x, y));
                s += d == WorkspaceAttractors::UNREACHED ? '#' : static_cast<char>('0' + d % 10);
            }
            s += '\n';
        }
        return s;
    }
}  // namespace

TEST_CASE("One wall: a single branching point behind the wall's end", "[roots][attractors]")
{
    // y=2  . . . . .
    // y=1  G . # . .
    // y=0  . . # . .
    const OccupancyGrid2D grid = gridFromRows({".....", "..#..", "..#.."});
    WorkspaceAttractors field(grid);
    field.computeBackward(at(grid, 0, 1));
    CHECK(depthMap(grid, field) == "11234\n01#34\n11#44\n");
    // (4,2) is first reached from (3,2), but its greedy predecessor toward the goal is (3,1) (squared
    // distance 9 < 10): (3,2) is a branching point. (4,1) also gets (3,2). (3,0) and (4,0) come from (3,1)
    // and inherit G.
    CHECK(field.backwardAttractors() == cells(grid, {{3, 2}}));
    CHECK(field.attractorOf(at(grid, 4, 2)) == at(grid, 3, 2));
    CHECK(field.attractorOf(at(grid, 4, 1)) == at(grid, 3, 2));
    CHECK(field.attractorOf(at(grid, 3, 0)) == at(grid, 0, 1));
    CHECK(field.attractorOf(at(grid, 4, 0)) == at(grid, 0, 1));
    CHECK(field.attractorOf(at(grid, 0, 1)) == at(grid, 0, 1));

    CHECK(field.rollout(at(grid, 4, 2)) == cells(grid, {{4, 2}, {3, 2}, {2, 2}, {1, 1}, {0, 1}}));
    CHECK(field.forwardAttractors(at(grid, 4, 2)) == cells(grid, {{3, 2}, {0, 1}}));
    CHECK(field.rollout(at(grid, 4, 0)) == cells(grid, {{4, 0}, {3, 1}, {2, 2}, {1, 1}, {0, 1}}));
    CHECK(field.forwardAttractors(at(grid, 4, 0)) == cells(grid, {{0, 1}}));

    SECTION("the same grid as a one-layer 3D grid gives the same answer")
    {
        OccupancyGrid3D grid3(Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 3, 1), 1.0);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            grid3.setOccupied(i, grid.occupied(i));
        WorkspaceAttractors field3(grid3);
        field3.computeBackward(at(grid, 0, 1));
        CHECK(field3.backwardAttractors() == field.backwardAttractors());
        CHECK(field3.depths() == field.depths());
        CHECK(field3.forwardAttractors(at(grid, 4, 2)) == field.forwardAttractors(at(grid, 4, 2)));
    }
    SECTION("an occupied start or goal moves to the nearest free or reached cell")
    {
        WorkspaceAttractors moved(grid);
        moved.computeBackward(
            at(grid, 2, 1));  // occupied: nearest free by squared distance, then index: (1,1)
        CHECK(moved.goalCell() == at(grid, 1, 1));
        CHECK(moved.rollout(at(grid, 2, 0)).front() == at(grid, 1, 0));
    }
}

TEST_CASE("L-shaped obstacle around the goal: one attractor at the corner of the long way round",
          "[roots][attractors]")
{
    // y=5  . . . . . .
    // y=4  . . . . . .
    // y=3  . # # # # .
    // y=2  . . G . # .
    // y=1  . . . . # .
    // y=0  . . . . . .
    const OccupancyGrid2D grid = gridFromRows({"......", "......", ".####.", "....#.", "....#.", "......"});
    WorkspaceAttractors field(grid);
    field.computeBackward(at(grid, 2, 2));
    CHECK(depthMap(grid, field) == "444567\n334566\n2####5\n2101#4\n2111#3\n222223\n");
    // (0,4) and (1,4) are both reached from (0,3), (0,4) first (face before diagonal). (0,4) then reaches
    // (0,5) and (1,5), whose greedy predecessor toward G is (1,4) (squared distance 5 < 8): (0,4) branches.
    // Every other cell's greedy predecessor is its BFS parent.
    CHECK(field.backwardAttractors() == cells(grid, {{0, 4}}));
    for (std::size_t c = 0; c < grid.cellCount(); ++c)
    {
        if (field.depth(c) == WorkspaceAttractors::UNREACHED)
            continue;
        const bool fromCorner = c == at(grid, 0, 5) || c == at(grid, 1, 5);
        CHECK(field.attractorOf(c) == (fromCorner ? at(grid, 0, 4) : at(grid, 2, 2)));
    }
    // From behind the far end: around the top, down the left side, into the corner.
    CHECK(field.rollout(at(grid, 5, 5)) ==
          cells(grid, {{5, 5}, {4, 4}, {3, 4}, {2, 4}, {1, 4}, {0, 3}, {1, 2}, {2, 2}}));
    CHECK(field.forwardAttractors(at(grid, 5, 5)) == cells(grid, {{2, 2}}));
    CHECK(field.rollout(at(grid, 0, 5)) == cells(grid, {{0, 5}, {0, 4}, {0, 3}, {1, 2}, {2, 2}}));
    CHECK(field.forwardAttractors(at(grid, 0, 5)) == cells(grid, {{0, 4}, {2, 2}}));
}

TEST_CASE("Box with one opening: an attractor just inside the opening and one outside it",
          "[roots][attractors]")
{
    // y=6  . . . . . . .
    // y=5  . # # # # # .
    // y=4  . # . . . # .
    // y=3  . # . . . . .     <- opening at (5,3)
    // y=2  . # . . . # .
    // y=1  . # # # # # .
    // y=0  G . . . . . .
    const OccupancyGrid2D grid =
        gridFromRows({".......", ".#####.", ".#...#.", ".#.....", ".#...#.", ".#####.", "......."});
    WorkspaceAttractors field(grid);
    field.computeBackward(at(grid, 0, 0));
    CHECK(depthMap(grid, field) == "6678901\n5#####0\n4#109#9\n3#10988\n2#109#7\n1#####6\n0123456\n");
    // (6,3) is reached from (6,2) before (5,3) (face before diagonal) and reaches (6,4), whose greedy
    // predecessor toward G is (5,3) (34 < 45). Inside, (4,3) reaches (3,3) first, whose greedy predecessor is
    // (4,2) (20 < 25); (4,3) also reaches (3,2) (greedy (4,2)) and (3,4) (greedy (4,3) itself: 25 < 32).
    CHECK(field.backwardAttractors() == cells(grid, {{6, 3}, {4, 3}}));
    for (auto xy : std::vector<std::pair<int, int>>{{2, 2}, {2, 3}, {2, 4}, {3, 3}, {3, 2}})
        CHECK(field.attractorOf(at(grid, xy.first, xy.second)) == at(grid, 4, 3));
    for (auto xy : std::vector<std::pair<int, int>>{{6, 4}, {6, 5}, {6, 6}})
        CHECK(field.attractorOf(at(grid, xy.first, xy.second)) == at(grid, 6, 3));
    CHECK(field.attractorOf(at(grid, 3, 4)) == at(grid, 0, 0));
    // From the back of the box: to the opening, out, down the right side, along the bottom.
    CHECK(field.rollout(at(grid, 2, 3)) == cells(grid, {{2, 3},
                                                        {3, 3},
                                                        {4, 3},
                                                        {5, 3},
                                                        {6, 2},
                                                        {6, 1},
                                                        {5, 0},
                                                        {4, 0},
                                                        {3, 0},
                                                        {2, 0},
                                                        {1, 0},
                                                        {0, 0}}));
    CHECK(field.forwardAttractors(at(grid, 2, 3)) == cells(grid, {{4, 3}, {0, 0}}));
    CHECK(field.forwardAttractors(at(grid, 6, 6)) == cells(grid, {{6, 3}, {0, 0}}));
    SECTION("a start inside a sealed pocket rolls out from the nearest reached cell")
    {
        OccupancyGrid2D sealed = grid;
        sealed.setOccupied(at(grid, 5, 3), true);
        WorkspaceAttractors closed(sealed);
        closed.computeBackward(at(sealed, 0, 0));
        CHECK(closed.depth(at(sealed, 3, 3)) == WorkspaceAttractors::UNREACHED);
        // From (3,3) the nearest reached cells are at squared distance 9: (3,0), (0,3), (6,3) and (3,6); the
        // lowest index wins.
        CHECK(closed.rollout(at(sealed, 3, 3)).front() == at(sealed, 3, 0));
    }
}

TEST_CASE("Free space: depth is the Chebyshev distance and there is no attractor", "[roots][attractors]")
{
    for (int n : {5, 9, 16})
    {
        OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d(n, n, n), 1.0);
        const Eigen::Vector3i goal(n / 3, n / 2, n - 1);
        WorkspaceAttractors field(grid);
        field.computeBackward(grid.index(goal));
        CHECK(field.backwardAttractors().empty());
        bool chebyshev = true;
        for (std::size_t c = 0; c < grid.cellCount(); ++c)
            chebyshev = chebyshev && field.depth(c) == (grid.cell(c) - goal).cwiseAbs().maxCoeff();
        CHECK(chebyshev);
        const auto path = field.rollout(grid.index({n - 1, 0, 0}));
        CHECK(static_cast<int>(path.size()) == field.depth(grid.index({n - 1, 0, 0})) + 1);
        CHECK(path.back() == grid.index(goal));
    }
}

TEST_CASE("3D wall with a hole: the rollout passes through the hole", "[roots][attractors]")
{
    // 9 x 9 x 9, wall at x = 4 with a single open cell (4, 7, 7); goal at (0, 1, 1), start at (8, 1, 1).
    OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d(9, 9, 9), 1.0);
    for (int z = 0; z < 9; ++z)
        for (int y = 0; y < 9; ++y)
            grid.setOccupied(grid.index({4, y, z}), !(y == 7 && z == 7));
    WorkspaceAttractors field(grid);
    field.computeBackward(grid.index({0, 1, 1}));
    const auto path = field.rollout(grid.index({8, 1, 1}));
    CHECK(std::find(path.begin(), path.end(), grid.index({4, 7, 7})) != path.end());
    // Depth through the hole: 5 steps to (3,6,6), one diagonal step into the hole, 6 steps down to (8,1,1).
    CHECK(field.depth(grid.index({4, 7, 7})) == 6);
    CHECK(field.depth(grid.index({8, 1, 1})) == 12);
    CHECK(!field.backwardAttractors().empty());
    // Every forward attractor is a backward attractor or the goal.
    for (std::size_t a : field.forwardAttractors(grid.index({8, 1, 1})))
    {
        const auto& back = field.backwardAttractors();
        CHECK((a == field.goalCell() || std::find(back.begin(), back.end(), a) != back.end()));
    }
    // Deterministic: a second run gives the same field.
    WorkspaceAttractors again(grid);
    again.computeBackward(grid.index({0, 1, 1}));
    CHECK(again.backwardAttractors() == field.backwardAttractors());
    CHECK(again.depths() == field.depths());
}

TEST_CASE("Bad cells throw InputError", "[roots][attractors]")
{
    OccupancyGrid2D grid(Eigen::Vector2d::Zero(), Eigen::Vector2d(2, 2), 1.0);
    WorkspaceAttractors field(grid);
    CHECK_THROWS_AS(field.computeBackward(4), ompl_mgs::InputError);
    CHECK_THROWS_AS(field.rollout(0), ompl_mgs::InputError);  // before computeBackward
    for (std::size_t i = 0; i < 4; ++i)
        grid.setOccupied(i, true);
    WorkspaceAttractors full(grid);
    CHECK_THROWS_AS(full.computeBackward(0), ompl_mgs::InputError);
}

TEST_CASE("Distance field: BFS depths in metres, filled through the wall, extended outside",
          "[roots][attractors]")
{
    // The one-wall grid as one 3D layer with 0.5 m cells: depths 11234 / 01#34 / 11#44 (top row y = 2).
    OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d(2.5, 1.5, 0.5), 0.5);
    grid.setOccupied(grid.index({2, 0, 0}), true);
    grid.setOccupied(grid.index({2, 1, 0}), true);
    WorkspaceAttractors field(grid);
    field.computeBackward(grid.index({0, 1, 0}));
    const ompl_mgs::WorkspaceDistanceField distance(grid, field);
    CHECK(distance.distance(grid.centre(Eigen::Vector3i(0, 1, 0))) == 0.0);
    CHECK(distance.distance(grid.centre(Eigen::Vector3i(4, 0, 0))) == 2.0);  // depth 4
    CHECK(distance.distance(grid.centre(Eigen::Vector3i(3, 1, 0))) == 1.5);  // depth 3
    // The wall cells take their nearest reached neighbour (depth 1) plus one step.
    CHECK(distance.steps(grid.index({2, 1, 0})) == 2);
    CHECK(distance.steps(grid.index({2, 0, 0})) == 2);
    // Outside the grid: the clamped cell plus the distance to the grid (3 m beyond x = 2.5 at cell (4,0)).
    CHECK(distance.distance(Eigen::Vector3d(5.5, 0.25, 0.25)) == Approx(2.0 + 3.0));
}

namespace
{
    /// Algorithm 2 as one pass, written out plainly: each cell's attractor is decided when the BFS first
    /// reaches it (the reference for the depth-first-then-attractors computation).
    struct EagerAttractors
    {
        std::vector<int> depth;
        std::vector<std::size_t> attractor;
        std::vector<std::size_t> backward;
    };

    EagerAttractors eagerAttractors(const OccupancyGrid3D& grid, const WorkspaceAttractors& layout,
                                    std::size_t goal)
    {
        const auto& offsets = layout.neighbourOffsets();
        const Eigen::Vector3i size = grid.size();
        auto inside = [&](const Eigen::Vector3i& c)
        {
            return (c.array() >= 0).all() && (c.array() < size.array()).all();
        };
        auto sq = [](const Eigen::Vector3i& a, const Eigen::Vector3i& b)
        {
            return (a - b).cast<std::int64_t>().squaredNorm();
        };
        EagerAttractors r;
        r.depth.assign(grid.cellCount(), -1);
        r.attractor.assign(grid.cellCount(), 0);
        std::vector<std::size_t> queue{goal};
        r.depth[goal] = 0;
        r.attractor[goal] = goal;
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            const std::size_t w = queue[head];
            const Eigen::Vector3i wc = layout.coordinates(w), ac = layout.coordinates(r.attractor[w]);
            for (const Eigen::Vector3i& o : offsets)
            {
                const Eigen::Vector3i nc = wc + o;
                if (!inside(nc))
                    continue;
                const std::size_t n = layout.index(nc);
                if (grid.occupied(n) || r.depth[n] != -1)
                    continue;
                r.depth[n] = r.depth[w] + 1;
                bool nearer = false;  // a reached neighbour of n, no deeper than w, strictly nearer to a
                for (const Eigen::Vector3i& p : offsets)
                {
                    const Eigen::Vector3i pc = nc + p;
                    if (!inside(pc))
                        continue;
                    const int d = r.depth[layout.index(pc)];
                    nearer = nearer || (d != -1 && d <= r.depth[w] && sq(pc, ac) < sq(wc, ac));
                }
                r.attractor[n] = nearer ? w : r.attractor[w];
                if (nearer && std::find(r.backward.begin(), r.backward.end(), w) == r.backward.end())
                    r.backward.push_back(w);
                queue.push_back(n);
            }
        }
        return r;
    }
}  // namespace

TEST_CASE("Attractors computed after the depths equal the one-pass Algorithm 2", "[roots][attractors]")
{
    for (unsigned seed : {1u, 2u, 3u, 4u})
    {
        std::mt19937 rng(seed);
        OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d(12, 10, 8), 1.0);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            grid.setOccupied(i, rng() % 100 < 30);
        const std::size_t goal = grid.index({1, 1, 1}), start = grid.index({10, 8, 6});
        grid.setOccupied(goal, false);
        grid.setOccupied(start, false);
        WorkspaceAttractors lazy(grid);
        REQUIRE(lazy.computeBackward(goal, {}, false));
        // Depths only so far: the attractors are not there to read.
        CHECK_FALSE(lazy.attractorsComputed());
        CHECK_THROWS_AS(lazy.backwardAttractors(), ompl_mgs::InputError);
        CHECK_THROWS_AS(lazy.rollout(start), ompl_mgs::InputError);
        // A stopped pass leaves none; the next one starts again.
        CHECK_FALSE(lazy.computeAttractors([] { return true; }));
        CHECK_FALSE(lazy.attractorsComputed());
        REQUIRE(lazy.computeAttractors());
        const EagerAttractors eager = eagerAttractors(grid, lazy, goal);
        INFO("seed " << seed);
        CHECK(lazy.depths() == std::vector<std::int32_t>(eager.depth.begin(), eager.depth.end()));
        CHECK(lazy.backwardAttractors() == eager.backward);
        std::size_t reached = 0;
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (eager.depth[i] != -1)
            {
                ++reached;
                CHECK(lazy.attractorOf(i) == eager.attractor[i]);
            }
        CHECK(reached > grid.cellCount() / 3);
        // The one-call form is the same.
        WorkspaceAttractors eagerForm(grid);
        REQUIRE(eagerForm.computeBackward(goal));
        CHECK(eagerForm.backwardAttractors() == lazy.backwardAttractors());
        CHECK(eagerForm.forwardAttractors(start) == lazy.forwardAttractors(start));
    }
}

TEST_CASE("Distance field on random grids: the fewest steps from a reached cell, by relaxation to a fixpoint",
          "[roots][attractors]")
{
    for (unsigned seed : {5u, 6u, 7u})
    {
        std::mt19937 rng(seed);
        OccupancyGrid3D grid(Eigen::Vector3d::Zero(), Eigen::Vector3d(11, 9, 7), 1.0);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            grid.setOccupied(i, rng() % 100 < 45);
        // A sealed pocket: a free cell walled in, unreachable, and a solid block the field must go into.
        for (int z = 2; z <= 4; ++z)
            for (int y = 2; y <= 4; ++y)
                for (int x = 6; x <= 8; ++x)
                    grid.setOccupied(grid.index({x, y, z}), !(x == 7 && y == 3 && z == 3));
        const std::size_t goal = grid.index({0, 0, 0});
        grid.setOccupied(goal, false);
        WorkspaceAttractors bfs(grid);
        REQUIRE(bfs.computeBackward(goal, {}, false));
        const ompl_mgs::WorkspaceDistanceField field(grid, bfs);
        REQUIRE(field.complete());
        // Reference: reached cells fixed at their depth, every other cell relaxed from all its neighbours
        // until nothing changes.
        std::vector<std::int64_t> ref(grid.cellCount(), std::numeric_limits<std::int64_t>::max() / 2);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (bfs.depth(i) != WorkspaceAttractors::UNREACHED)
                ref[i] = bfs.depth(i);
        for (bool changed = true; changed;)
        {
            changed = false;
            for (std::size_t i = 0; i < grid.cellCount(); ++i)
            {
                if (bfs.depth(i) != WorkspaceAttractors::UNREACHED)
                    continue;
                const Eigen::Vector3i c = bfs.coordinates(i);
                for (const Eigen::Vector3i& o : bfs.neighbourOffsets())
                {
                    const Eigen::Vector3i n = c + o;
                    if ((n.array() < 0).any() || (n.array() >= grid.size().array()).any())
                        continue;
                    if (ref[bfs.index(n)] + 1 < ref[i])
                    {
                        ref[i] = ref[bfs.index(n)] + 1;
                        changed = true;
                    }
                }
            }
        }
        INFO("seed " << seed);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            CHECK(field.steps(i) == ref[i]);
        CHECK(bfs.depth(grid.index({7, 3, 3})) == WorkspaceAttractors::UNREACHED);
        CHECK(field.steps(grid.index({7, 3, 3})) > 0);
    }
}
