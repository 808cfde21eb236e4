// MGS overhead against the number of sub-graphs (the paper's appendix figure "computational overhead vs.
// number of sub-graphs"): expansions per second and the ratio (connect + merge + bookkeeping time) /
// expansion time, for m = 1, 2, 5, 10, 20 on seeded random 3D grids (26-connected) with random roots.
// A validity check on a grid costs nanoseconds; --check-us adds a busy wait per check to emulate a robot's
// collision check (FCL on a Panda: 10-60 us), which is what makes the ratio meaningful.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace ob = ompl::base;
using namespace ompl_mgs;

namespace
{
    struct Grid3
    {
        int n = 0;
        std::vector<std::uint8_t> blocked;
        bool isFree(int x, int y, int z) const
        {
            return x >= 0 && y >= 0 && z >= 0 && x < n && y < n && z < n &&
                   !blocked[(std::size_t(z) * n + y) * n + x];
        }
    };

    class GridChecker : public ob::StateValidityChecker
    {
      public:
        GridChecker(const ob::SpaceInformationPtr& si, const Grid3& grid, double checkMicros)
            : ob::StateValidityChecker(si), grid_(grid), checkMicros_(checkMicros)
        {
        }
        bool isValid(const ob::State* state) const override
        {
            if (checkMicros_ > 0.0)
            {
                const auto until = std::chrono::steady_clock::now() +
                                   std::chrono::duration<double, std::micro>(checkMicros_);
                while (std::chrono::steady_clock::now() < until)
                {
                }
            }
            const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return grid_.isFree(int(std::lround(v[0])), int(std::lround(v[1])), int(std::lround(v[2])));
        }

      private:
        const Grid3& grid_;
        double checkMicros_;
    };

    struct Problem
    {
        Grid3 grid;
        std::array<int, 3> start, goal;
        std::vector<std::vector<double>> roots;  // up to 20
    };

    std::array<int, 3> freeCell(const Grid3& g, std::mt19937& rng)
    {
        for (;;)
        {
            std::array<int, 3> c{int(rng() % g.n), int(rng() % g.n), int(rng() % g.n)};
            if (g.isFree(c[0], c[1], c[2]))
                return c;
        }
    }

    Problem makeProblem(int n, double density, std::uint32_t seed)
    {
        Problem p;
        std::mt19937 rng(seed);
        p.grid.n = n;
        p.grid.blocked.resize(std::size_t(n) * n * n);
        std::bernoulli_distribution blocked(density);
        for (auto& b : p.grid.blocked)
            b = blocked(rng) ? 1 : 0;
        // A wall across the middle with a few holes makes the problems need search, not a straight run.
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                p.grid.blocked[(std::size_t(z) * n + y) * n + n / 2] = (y % 9 == 4 && z % 9 == 4) ? 0 : 1;
        do
        {
            p.start = freeCell(p.grid, rng);
        } while (p.start[0] >= n / 2);
        do
        {
            p.goal = freeCell(p.grid, rng);
        } while (p.goal[0] <= n / 2);
        for (int i = 0; i < 20; ++i)
        {
            const auto c = freeCell(p.grid, rng);
            p.roots.push_back({double(c[0]), double(c[1]), double(c[2])});
        }
        return p;
    }

    std::vector<MotionPrimitive> twentySix()
    {
        std::vector<MotionPrimitive> moves;
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (dx || dy || dz)
                    {
                        MotionPrimitive p;
                        p.delta = {dx, dy, dz};
                        p.cost = std::sqrt(double(dx * dx + dy * dy + dz * dz));
                        moves.push_back(p);
                    }
        return moves;
    }
}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"MGS overhead vs number of sub-graphs on random 3D grids"};
    std::vector<unsigned int> ms{1, 2, 5, 10, 20};
    int problems = 10;
    int size = 30;
    double density = 0.2;
    double checkMicros = 0.0;
    double epsilon = 50.0;
    double radius = -2.0;
    double seconds = 10.0;
    bool noRefresh = false;
    app.add_option("--m", ms, "sub-graph counts (anchor included)");
    app.add_option("--problems", problems, "seeded problems per m");
    app.add_option("--size", size, "grid cells per axis");
    app.add_option("--density", density, "probability of a blocked cell");
    app.add_option("--check-us", checkMicros, "busy wait per validity check (emulated collision check), us");
    app.add_option("--epsilon", epsilon, "MGS epsilon");
    app.add_option("--connect-radius", radius, "MGS connect_radius (default: MGS's own)");
    app.add_option("--seconds", seconds, "time limit per run");
    app.add_flag("--no-refresh", noRefresh, "no lazy h_connect re-evaluation");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    std::printf("# %d problems of %d^3 cells, density %.2f, check %.1f us, epsilon %g%s\n", problems, size,
                density, checkMicros, epsilon, noRefresh ? ", no key refresh" : "");
    std::printf("%4s %7s %10s %9s %10s %9s %9s %9s %9s %7s %7s\n", "m", "solved", "expansions", "time_s",
                "exp_per_s", "expand_s", "connect_s", "merge_s", "bookkp_s", "ratio", "merges");
    for (unsigned int m : ms)
    {
        std::size_t expansions = 0, merges = 0;
        int solved = 0;
        double total = 0.0, expand = 0.0, connect = 0.0, mergeTime = 0.0, bookkeeping = 0.0;
        for (int k = 0; k < problems; ++k)
        {
            const Problem p = makeProblem(size, density, 1000u + static_cast<std::uint32_t>(k));
            auto space = std::make_shared<ob::RealVectorStateSpace>(3);
            space->setBounds(-0.5, size - 0.5);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<GridChecker>(si, p.grid, checkMicros));
            si->setStateValidityCheckingResolution(0.095 / space->getMaximumExtent());
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> s(space), g(space);
            for (int i = 0; i < 3; ++i)
            {
                s[i] = p.start[i];
                g[i] = p.goal[i];
            }
            pdef->setStartAndGoalStates(s, g, 1e-9);
            MGS mgs(si);
            mgs.setResolution("1");
            mgs.setPrimitives(twentySix());
            mgs.setGoalThreshold(0.0);
            mgs.setEpsilon(epsilon);
            mgs.setMaxSubgraphs(m);
            mgs.setRefreshKeys(!noRefresh);
            if (radius > -2.0)
                mgs.setConnectRadius(radius);
            if (m > 2)
                mgs.setFixedRoots(
                    std::vector<std::vector<double>>(p.roots.begin(), p.roots.begin() + (m - 2)));
            else if (m == 1)
                mgs.setRootSelection("none");
            mgs.setProblemDefinition(pdef);
            mgs.setup();
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = mgs.solve(seconds);
            total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            solved += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
            const MgsStats& st = mgs.search()->stats();
            expansions += st.expansions;
            merges += st.merges;
            expand += st.timeExpand;
            connect += st.timeConnect;
            mergeTime += st.timeMerge;
            bookkeeping += st.timeBookkeeping;
        }
        const double ratio = expand > 0.0 ? (connect + mergeTime + bookkeeping) / expand : 0.0;
        std::printf("%4u %4d/%-2d %10zu %9.3f %10.0f %9.3f %9.3f %9.3f %9.3f %7.3f %7.1f\n", m, solved,
                    problems, expansions, total, expansions / std::max(total, 1e-9), expand, connect,
                    mergeTime, bookkeeping, ratio, double(merges) / problems);
    }
    return 0;
}
