// bench_validity: state and motion checks per second, plain FCL against the cover checker, side by side in
// one run (rounds alternate between them, so a change of machine load hits both alike). Robots: the Panda
// with primitive (panda.urdf) and meshed (panda_mesh.urdf) links in a shelf scene, and the Ridgeback + UR10e
// in a warehouse scene. The same random configurations (uniform in the joint limits, fixed seed) and the same
// random motions (from valid configurations, up to --motion-length rad) go through every checker; the
// answers are compared too (a mismatch is an error).
//
//   bench_validity [--configs N] [--motions M] [--seed S] [--min-seconds T] [--robot NAME]...
//                  [--profile states|motions]
//
// Checkers: "fcl" is FCL with OMPL's DiscreteMotionValidator (the checking of earlier versions); "covers"
// is the default RobotValidityChecker with certified motions; "covers/sampled" checks motions at the
// resolution only (OMPL's answers, faster).

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
    using Clock = std::chrono::steady_clock;

    struct Robot
    {
        std::string name, urdf, srdf, group, scene;
    };

    /// Full positions drawn uniformly within the group's joint limits (angles in [-pi, pi)).
    std::vector<std::vector<double>> randomPositions(const ompl_mgs::ProblemContext& context,
                                                     std::size_t count, std::mt19937& engine)
    {
        std::vector<std::vector<double>> all;
        for (std::size_t i = 0; i < count; ++i)
        {
            std::vector<double> q = context.startPositions;
            for (const int v : context.group.variables)
            {
                const auto k = static_cast<std::size_t>(v);
                const bool angle = context.robot->variableIsAngle(k);
                const double lo = angle ? -M_PI : context.robot->variableLower(k);
                const double hi = angle ? M_PI : context.robot->variableUpper(k);
                q[k] = lo + (hi - lo) * ompl_mgs::uniformUnit(engine);
            }
            all.push_back(std::move(q));
        }
        return all;
    }

    /// Runs each job over its whole input in alternating rounds until every job has run minSeconds;
    /// returns items per second per job.
    std::vector<double> alternate(const std::vector<std::function<std::size_t()>>& jobs, double minSeconds)
    {
        std::vector<double> seconds(jobs.size(), 0.0);
        std::vector<std::size_t> items(jobs.size(), 0);
        for (const auto& job : jobs)
            job();  // warm-up: scratch sets, caches
        for (bool done = false; !done;)
        {
            done = true;
            for (std::size_t j = 0; j < jobs.size(); ++j)
            {
                const auto begin = Clock::now();
                items[j] += jobs[j]();
                seconds[j] += std::chrono::duration<double>(Clock::now() - begin).count();
                done = done && seconds[j] >= minSeconds;
            }
        }
        std::vector<double> rates;
        for (std::size_t j = 0; j < jobs.size(); ++j)
            rates.push_back(static_cast<double>(items[j]) / seconds[j]);
        return rates;
    }
}  // namespace

int main(int argc, char** argv)
{
    std::size_t configs = 10000, motions = 2000;
    std::uint32_t seed = 1;
    double minSeconds = 2.0, motionLength = 0.5;
    std::vector<std::string> only;
    const std::string source = OMPL_MGS_SOURCE_DIR;
    const std::string panda = source + "/robots/panda";
    const std::string mobile = source + "/robots/ridgeback_ur10e";

    CLI::App app{"State and motion checks per second: plain FCL against the cover checker", "bench_validity"};
    app.add_option("--configs", configs, "random configurations per robot")->check(CLI::PositiveNumber);
    app.add_option("--motions", motions, "random motions per robot")->check(CLI::PositiveNumber);
    app.add_option("--motion-length", motionLength, "longest motion (rad, joint space)");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--min-seconds", minSeconds, "least time spent per checker and measurement");
    app.add_option("--robot", only, "only these robots (panda, panda_mesh, ridgeback)");
    std::string profile;
    app.add_option("--profile", profile,
                   "run only the cover checker's state or motion job for --min-seconds (for a profiler)")
        ->check(CLI::IsMember({"states", "motions"}));
    CLI11_PARSE(app, argc, argv);

    const std::vector<Robot> robots{
        {"panda", panda + "/panda.urdf", panda + "/panda.srdf", "panda_arm",
         source + "/benchmark_configs/micro/panda_shelf.yaml"},
        {"panda_mesh", panda + "/panda_mesh.urdf", panda + "/panda.srdf", "panda_arm",
         source + "/benchmark_configs/micro/panda_shelf.yaml"},
        {"ridgeback", mobile + "/ridgeback_ur10e.urdf", mobile + "/ridgeback_ur10e.srdf",
         "mobile_manipulator", source + "/benchmark_configs/scenarios/mm_warehouse/scene0001.yaml"}};
    try
    {
        ompl_mgs::PackageResolver packages;
        packages.addPackage("panda", panda);
        std::printf("%zu configurations and %zu motions (<= %.2f rad) per robot, seed %u\n", configs, motions,
                    motionLength, seed);
        std::printf("%-11s %-15s %12s %12s %9s %9s\n", "robot", "checker", "states/s", "motions/s",
                    "x states", "x motions");
        for (const Robot& r : robots)
        {
            if (!only.empty() && std::find(only.begin(), only.end(), r.name) == only.end())
                continue;
            const auto robot = ompl_mgs::RobotModel::load(r.urdf, r.srdf, packages);
            const ompl_mgs::PlanningScene scene = ompl_mgs::readPlanningScene(r.scene);
            ompl_mgs::MotionPlanRequest request;
            request.groupName = r.group;
            const auto build = [&](ompl_mgs::ValidityOptions validity)
            {
                return ompl_mgs::ProblemContext::build(robot, scene, r.scene, request, "request", "",
                                                       packages, ompl_mgs::ProblemFiles().motionResolution,
                                                       0.0, validity);
            };
            const auto fcl = build({ompl_mgs::StateCheck::Fcl, ompl_mgs::MotionCheck::Sampled});
            const auto covers = build({});
            const ompl_mgs::RobotMotionValidator sampled(covers->si.get(), covers->checker,
                                                         ompl_mgs::MotionCheck::Sampled);

            std::mt19937 engine(seed);
            const auto states = randomPositions(*fcl, configs, engine);
            std::vector<std::pair<ompl::base::ScopedState<>, ompl::base::ScopedState<>>> pairs;
            std::size_t mismatches = 0, validStates = 0;
            for (const auto& q : states)
            {
                const bool valid = fcl->checker->isValidFull(q.data());
                mismatches += valid != covers->checker->isValidFull(q.data()) ? 1 : 0;
                validStates += valid ? 1 : 0;
            }
            // Motions: from a valid configuration toward a random one, cut to a random length.
            for (std::size_t i = 0; pairs.size() < motions && i < 100 * motions; ++i)
            {
                const auto& a = states[i % states.size()];
                if (!fcl->checker->isValidFull(a.data()))
                    continue;
                std::vector<double> b = randomPositions(*fcl, 1, engine).front();
                double length = 0.0;
                for (const int v : fcl->group.variables)
                    length += std::pow(b[static_cast<std::size_t>(v)] - a[static_cast<std::size_t>(v)], 2);
                length = std::sqrt(length);
                const double keep = motionLength * ompl_mgs::uniformUnit(engine) / std::max(length, 1e-12);
                for (const int v : fcl->group.variables)
                {
                    const auto k = static_cast<std::size_t>(v);
                    b[k] = a[k] + std::min(1.0, keep) * (b[k] - a[k]);
                }
                ompl::base::ScopedState<> from(fcl->space), to(fcl->space);
                fcl->checker->mapping().fromFull(*fcl->space, a.data(), from.get());
                fcl->checker->mapping().fromFull(*fcl->space, b.data(), to.get());
                pairs.emplace_back(from, to);
            }
            std::size_t motionMismatches = 0, validMotions = 0, certifiedValid = 0, certifiedWrong = 0;
            double resolutionStates = 0.0;
            for (const auto& [from, to] : pairs)
            {
                resolutionStates += fcl->space->validSegmentCount(from.get(), to.get());
                const bool valid = fcl->si->checkMotion(from.get(), to.get());
                const bool certified = covers->si->checkMotion(from.get(), to.get());
                validMotions += valid ? 1 : 0;
                motionMismatches += valid != sampled.checkMotion(from.get(), to.get()) ? 1 : 0;
                certifiedValid += certified ? 1 : 0;
                certifiedWrong += certified && !valid ? 1 : 0;
            }

            const auto stateJob = [&](const ompl_mgs::ProblemContext& context)
            {
                return [&]()
                {
                    for (const auto& q : states)
                        context.checker->isValidFull(q.data());
                    return states.size();
                };
            };
            const auto motionJob = [&](const ompl::base::MotionValidator& validator)
            {
                return [&]()
                {
                    for (const auto& [from, to] : pairs)
                        validator.checkMotion(from.get(), to.get());
                    return pairs.size();
                };
            };
            if (!profile.empty())
            {
                const double rate = alternate({profile == "states"
                                                   ? std::function<std::size_t()>(stateJob(*covers))
                                                   : std::function<std::size_t()>(
                                                         motionJob(*covers->motionValidator))},
                                              minSeconds)
                                        .front();
                std::printf("%-11s %-15s %12.0f %s/s (profile run)\n", r.name.c_str(), "covers", rate,
                            profile.c_str());
                continue;
            }
            covers->checker->resetCounters();
            const std::vector<double> stateRates = alternate({stateJob(*fcl), stateJob(*covers)}, minSeconds);
            const ompl_mgs::CheckerCounters counted = covers->checker->counters();
            const std::vector<double> motionRates =
                alternate({motionJob(*fcl->si->getMotionValidator()), motionJob(*covers->motionValidator),
                           motionJob(sampled)},
                          minSeconds);
            // States looked at per motion, certified and sampled (one pass each).
            covers->checker->resetCounters();
            motionJob (*covers->motionValidator)();
            const ompl_mgs::CheckerCounters certifiedCounts = covers->checker->counters();
            covers->checker->resetCounters();
            motionJob(sampled)();
            const ompl_mgs::CheckerCounters sampledCounts = covers->checker->counters();
            std::printf("%-11s %-15s %12.0f %12.0f %9s %9s\n", r.name.c_str(), "fcl", stateRates[0],
                        motionRates[0], "1.00", "1.00");
            std::printf("%-11s %-15s %12.0f %12.0f %9.2f %9.2f\n", r.name.c_str(), "covers", stateRates[1],
                        motionRates[1], stateRates[1] / stateRates[0], motionRates[1] / motionRates[0]);
            std::printf("%-11s %-15s %12s %12.0f %9s %9.2f\n", r.name.c_str(), "covers/sampled", "",
                        motionRates[2], "", motionRates[2] / motionRates[0]);
            const double n = static_cast<double>(std::max<std::uint64_t>(counted.states, 1));
            std::printf(
                "  %s: valid states %.1f%%, state mismatches %zu; valid motions %.1f%% (certified %.1f%%), "
                "sampled mismatches %zu, certified-but-invalid %zu\n",
                r.name.c_str(), 100.0 * validStates / states.size(), mismatches,
                100.0 * validMotions / std::max<std::size_t>(pairs.size(), 1),
                100.0 * certifiedValid / std::max<std::size_t>(pairs.size(), 1), motionMismatches,
                certifiedWrong);
            std::printf(
                "  %s: covers decided %.1f%% free, %.1f%% contact; limits %.1f%%, FCL %.1f%% "
                "(%.2f pair tests per state)\n",
                r.name.c_str(), 100.0 * counted.coverFree / n, 100.0 * counted.coverContact / n,
                100.0 * counted.byLimits / n, 100.0 * counted.byFcl / n, counted.fclPairs / n);
            const double m = static_cast<double>(std::max<std::size_t>(pairs.size(), 1));
            std::printf(
                "  %s: states per motion: certified %.1f (%.1f between the resolution's), sampled %.1f, "
                "plain FCL up to %.1f; exact clearances per motion: certified %.2f, sampled %.2f\n",
                r.name.c_str(), certifiedCounts.motionStates / m, certifiedCounts.finerStates / m,
                sampledCounts.motionStates / m, resolutionStates / m, certifiedCounts.exactClearances / m,
                sampledCounts.exactClearances / m);
            if (mismatches + motionMismatches + certifiedWrong > 0)
            {
                std::fprintf(stderr, "bench_validity: the checkers disagree\n");
                return 1;
            }
        }
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << e.what() << '\n';
        return 2;
    }
    return 0;
}
