// bench_validity: validity checks per second of the FCL checker for the Panda in a shelf scene, with the
// primitive model (robots/panda/panda.urdf) and the meshed model (panda_mesh.urdf), on the same random
// configurations (uniform in the joint limits, fixed seed, so valid and invalid states mix).
//
//   bench_validity [--configs N] [--seed S] [--scene FILE] [--min-seconds T]

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/scene/SceneYaml.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
    struct Measurement
    {
        double checksPerSecond{0.0};
        double validFraction{0.0};
        std::size_t checks{0};
    };

    /// Group states drawn uniformly within the joint limits.
    std::vector<ompl::base::ScopedState<>> randomStates(const ompl_mgs::ProblemContext& context,
                                                        std::size_t count, std::uint64_t seed)
    {
        std::mt19937_64 generator(seed);
        std::vector<ompl::base::ScopedState<>> states;
        states.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
        {
            ompl::base::ScopedState<> state(context.space);
            for (std::size_t k = 0; k < context.group.variables.size(); ++k)
            {
                const auto v = static_cast<std::size_t>(context.group.variables[k]);
                std::uniform_real_distribution<double> uniform(context.robot->variableLower(v),
                                                               context.robot->variableUpper(v));
                state[k] = uniform(generator);
            }
            states.push_back(state);
        }
        return states;
    }

    /// Checks every state, repeating the whole set until minSeconds have passed.
    Measurement measure(const ompl_mgs::ProblemContext& context,
                        const std::vector<ompl::base::ScopedState<>>& states, double minSeconds)
    {
        using Clock = std::chrono::steady_clock;
        std::size_t valid = 0;
        for (const auto& state : states)  // warm-up pass; also counts the valid states
            valid += context.checker->isValid(state.get()) ? 1 : 0;
        Measurement m;
        m.validFraction = static_cast<double>(valid) / static_cast<double>(states.size());
        const auto begin = Clock::now();
        double elapsed = 0.0;
        do
        {
            for (const auto& state : states)
                context.checker->isValid(state.get());
            m.checks += states.size();
            elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
        } while (elapsed < minSeconds);
        m.checksPerSecond = static_cast<double>(m.checks) / elapsed;
        return m;
    }
}  // namespace

int main(int argc, char** argv)
{
    std::size_t configs = 10000;
    std::uint64_t seed = 1;
    double minSeconds = 2.0;
    std::string scene = std::string(OMPL_MGS_SOURCE_DIR) + "/benchmark_configs/micro/panda_shelf.yaml";
    const std::string panda = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda";

    CLI::App app{"Validity checks per second: Panda (primitive and meshed) in a shelf scene",
                 "bench_validity"};
    app.add_option("--configs", configs, "random configurations per model")->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "random seed of the configurations");
    app.add_option("--scene", scene, "MoveIt scene YAML");
    app.add_option("--min-seconds", minSeconds, "least time spent checking per model");
    CLI11_PARSE(app, argc, argv);

    try
    {
        ompl_mgs::PackageResolver packages;
        packages.addPackage("panda", panda);
        const ompl_mgs::PlanningScene world = ompl_mgs::readPlanningScene(scene);
        ompl_mgs::MotionPlanRequest request;
        request.groupName = "panda_arm";

        std::printf("scene %s, %zu configurations, seed %llu\n", scene.c_str(), configs,
                    static_cast<unsigned long long>(seed));
        std::printf("%-16s %12s %10s %8s\n", "model", "checks/s", "us/check", "valid");
        double perCheck[2] = {0.0, 0.0};
        const char* models[2] = {"panda.urdf", "panda_mesh.urdf"};
        for (int m = 0; m < 2; ++m)
        {
            const auto robot =
                ompl_mgs::RobotModel::load(panda + "/" + models[m], panda + "/panda.srdf", packages);
            const auto context =
                ompl_mgs::ProblemContext::build(robot, world, scene, request, "request", "", packages);
            const auto states = randomStates(*context, configs, seed);
            const Measurement result = measure(*context, states, minSeconds);
            perCheck[m] = 1e6 / result.checksPerSecond;
            std::printf("%-16s %12.0f %10.2f %7.1f%%\n", models[m], result.checksPerSecond, perCheck[m],
                        100.0 * result.validFraction);
        }
        std::printf("mesh/primitive time per check: %.2f\n", perCheck[1] / perCheck[0]);
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << e.what() << '\n';
        return 2;
    }
    return 0;
}
