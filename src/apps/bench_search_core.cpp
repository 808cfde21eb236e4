// Throughput of the search core: expansions per second of WAStar, FocalSearch and MGS on a 7-joint planar arm
// among circles, whose analytic checker costs about a microsecond, so the numbers measure the search code,
// not collision checking. Each planner runs to a fixed expansion budget (max_expansions), so two builds do
// the same work and their times compare directly; run them one after the other on an idle machine:
//   bench_search_core [--expansions N] [--repeat R]
// Uses the planners' public parameters only, so the same file builds against older trees.

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/planners/FocalSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/WAStar.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
using namespace ompl_mgs;

namespace
{
    constexpr int JOINTS = 7;
    constexpr double LINK = 0.14;

    bool armValid(const ob::State* s)
    {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        struct Circle
        {
            double x, y, r;
        };
        static constexpr Circle circles[] = {{0.55, 0.25, 0.12}, {0.3, 0.6, 0.1}, {-0.4, 0.5, 0.15}};
        double x = 0, y = 0, a = 0;
        for (int j = 0; j < JOINTS; ++j)
        {
            a += q[j];
            const double nx = x + LINK * std::cos(a), ny = y + LINK * std::sin(a);
            for (const Circle& c : circles)
                for (double t : {0.5, 1.0})
                {
                    const double px = x + t * (nx - x), py = y + t * (ny - y);
                    if ((px - c.x) * (px - c.x) + (py - c.y) * (py - c.y) < c.r * c.r)
                        return false;
                }
            x = nx;
            y = ny;
        }
        return true;
    }

    struct Result
    {
        double seconds;
        unsigned long expansions;
        std::string status;
    };

    Result runOnce(const std::shared_ptr<ob::Planner>& planner, const ob::ProblemDefinitionPtr& pdef)
    {
        pdef->clearSolutionPaths();
        planner->setProblemDefinition(pdef);
        planner->setup();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(600.0);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ob::PlannerData data(planner->getSpaceInformation());
        planner->getPlannerData(data);
        return {s, std::stoul(data.properties.at("expansions INTEGER")), status.asString()};
    }
}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"Expansions per second of the lattice planners on a 7-joint arm (analytic checker)"};
    unsigned int budget = 20000;
    int repeat = 3;
    app.add_option("--expansions", budget, "expansion budget of each run");
    app.add_option("--repeat", repeat, "runs per planner (the fastest counts)");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    auto space = std::make_shared<ob::RealVectorStateSpace>(JOINTS);
    space->setBounds(-3.14, 3.14);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(armValid);
    si->setStateValidityCheckingResolution(0.02 / space->getMaximumExtent());  // 0.02 rad steps
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    for (int j = 0; j < JOINTS; ++j)
    {
        // The same expansions in every build (the search is deterministic), solved or stopped by the budget.
        start[j] = j == 0 ? -0.3 : 0.05;
        goal[j] = j == 0 ? 1.6 : -0.1;
    }
    pdef->setStartAndGoalStates(start, goal);

    const std::string resolution = std::to_string(3.14159265358979 / 180.0);
    auto make = [&](const std::string& name) -> std::shared_ptr<ob::Planner>
    {
        std::shared_ptr<ob::Planner> p;
        if (name == "WAStar")
            p = std::make_shared<WAStar>(si);
        else if (name == "FocalSearch")
            p = std::make_shared<FocalSearch>(si);
        else
            p = std::make_shared<MGS>(si);
        p->params().setParam("resolution", resolution);
        p->params().setParam("max_expansions", std::to_string(budget));
        if (name == "WAStar")
            p->params().setParam("weight", "2");
        return p;
    };
    std::printf("planner      status                   expansions   best s    expansions/s\n");
    for (const std::string name : {"WAStar", "FocalSearch", "MGS"})
    {
        Result best{1e300, 0, ""};
        for (int r = 0; r < repeat; ++r)
        {
            const Result res = runOnce(make(name), pdef);
            if (res.seconds < best.seconds)
                best = res;
        }
        std::printf("%-12s %-24s %10lu %9.3f %14.0f\n", name.c_str(), best.status.c_str(), best.expansions,
                    best.seconds, best.expansions / best.seconds);
    }
    return 0;
}
