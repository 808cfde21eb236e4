// tool_validity_diff: the differential test of the cover checker against plain FCL at scale (docs/scene.md):
// for one robot, the first scenes of each of its scenario folders, the same random and near-contact states
// and the same motions through both. Prints per scene and in total how many answers differ (contacts within
// FCL's own tolerance counted apart); exit status 1 on any difference.
//
//   tool_validity_diff --robot panda_mesh [--states 1000000] [--scenes 4] [--motions 20000] [--padding 0]
//
// Robots: panda (capsules), panda_mesh (robots/panda/panda_mesh.urdf, package panda=robots/panda), ridgeback.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ValidityComparison.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    std::string robot = "panda_mesh";
    std::size_t states = 1000000, motions = 20000;
    int scenes = 4;
    double padding = 0.0, maxMotion = 0.5;
    std::uint32_t seed = 1;
    const std::string source = OMPL_MGS_SOURCE_DIR;
    CLI::App app{"Cover checker against plain FCL on the scenario scenes of one robot", "tool_validity_diff"};
    app.add_option("--robot", robot, "panda, panda_mesh or ridgeback")
        ->check(CLI::IsMember({"panda", "panda_mesh", "ridgeback"}));
    app.add_option("--states", states, "states in all (half uniform, half near contact)");
    app.add_option("--scenes", scenes, "scenes per scenario folder (the first ones)")
        ->check(CLI::Range(1, 100));
    app.add_option("--motions", motions, "motions in all");
    app.add_option("--max-motion", maxMotion, "longest motion (rad)");
    app.add_option("--padding", padding, "link padding (m), both checkers");
    app.add_option("--seed", seed, "seed of the states");
    CLI11_PARSE(app, argc, argv);

    const bool panda = robot != "ridgeback";
    const std::vector<std::string> folders =
        panda ? std::vector<std::string>{"panda_shelf", "panda_bin", "panda_cage"}
              : std::vector<std::string>{"mm_deep_shelf", "mm_passage", "mm_table", "mm_warehouse",
                                         "nav_xytheta"};
    ompl_mgs::ProblemFiles files;
    files.urdf = source + (robot == "panda" ? "/robots/panda/panda.urdf"
                           : panda          ? "/robots/panda/panda_mesh.urdf"
                                            : "/robots/ridgeback_ur10e/ridgeback_ur10e.urdf");
    files.srdf =
        source + (panda ? "/robots/panda/panda.srdf" : "/robots/ridgeback_ur10e/ridgeback_ur10e.srdf");
    files.packages = {{"panda", source + "/robots/panda"}};
    files.padding = padding;
    const std::size_t parts = folders.size() * static_cast<std::size_t>(scenes);
    try
    {
        std::printf("%s, padding %g: %zu states and %zu motions over %zu scenes\n", robot.c_str(), padding,
                    states, motions, parts);
        std::printf("%-28s %9s %7s %9s %9s %8s %9s %9s\n", "scene", "states", "valid", "differ", "tolerance",
                    "motions", "m.differ", "cert.bad");
        ompl_mgs::ComparisonResult total;
        const auto begin = std::chrono::steady_clock::now();
        std::size_t index = 0;
        for (const std::string& folder : folders)
            for (int k = 1; k <= scenes; ++k, ++index)
            {
                char name[32];
                std::snprintf(name, sizeof(name), "%04d.yaml", k);
                const std::string dir = source + "/benchmark_configs/scenarios/" + folder + "/";
                files.scene = dir + "scene" + name;
                files.request = dir + "request" + name;
                if (!std::filesystem::exists(files.scene))
                    throw ompl_mgs::InputError(files.scene, "scene not found");
                files.validity = {ompl_mgs::StateCheck::Fcl, ompl_mgs::MotionCheck::Sampled};
                const auto reference = ompl_mgs::ProblemContext::load(files);
                files.validity = {};
                const auto covers = ompl_mgs::ProblemContext::load(files);
                // The states split evenly over the scenes (the remainder to the first ones).
                const std::size_t share = states / parts + (index < states % parts ? 1 : 0);
                ompl_mgs::ComparisonSettings settings;
                settings.randomStates = share - share / 2;
                settings.nearStates = share / 2;
                settings.motions = motions / parts + (index < motions % parts ? 1 : 0);
                settings.maxMotion = maxMotion;
                settings.seed = seed + static_cast<std::uint32_t>(index);
                const ompl_mgs::ComparisonResult r = ompl_mgs::compareValidity(*reference, *covers, settings);
                std::printf(
                    "%-28s %9zu %6.1f%% %9zu %9zu %8zu %9zu %9zu\n", (folder + "/scene" + name).c_str(),
                    r.states, 100.0 * r.referenceValid / std::max<std::size_t>(r.states, 1), r.disagreements,
                    r.toleranceDisagreements, r.motions, r.motionDisagreements, r.certifiedButInvalid);
                std::fflush(stdout);
                total += r;
            }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        std::printf("%-28s %9zu %6.1f%% %9zu %9zu %8zu %9zu %9zu\n", "total", total.states,
                    100.0 * total.referenceValid / std::max<std::size_t>(total.states, 1),
                    total.disagreements, total.toleranceDisagreements, total.motions,
                    total.motionDisagreements, total.certifiedButInvalid);
        std::printf("near-contact states %zu; valid motions %zu (certified valid %zu); %.0f s\n",
                    total.nearStates, total.referenceValidMotions, total.certifiedValid, seconds);
        for (const std::string& e : total.examples)
            std::printf("  %s\n", e.c_str());
        return total.disagreements + total.toleranceDisagreements + total.motionDisagreements +
                           total.certifiedButInvalid >
                       0
                   ? 1
                   : 0;
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << e.what() << '\n';
        return 2;
    }
}
