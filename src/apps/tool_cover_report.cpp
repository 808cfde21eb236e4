// tool_cover_report: the sphere covers a robot's collision bodies get at load time (SphereCover.h): spheres
// per level, how far each level can reach past the body, and the volume excess measured on a sample grid.
//
//   tool_cover_report --urdf robots/panda/panda_mesh.urdf --package panda=robots/panda [--samples 60]

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/robot/SphereCover.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    std::string urdf, srdf;
    std::vector<std::string> packageFlags;
    int samples = 60;
    CLI::App app{"Sphere covers of a robot's collision bodies: sizes, overshoot, volume excess",
                 "tool_cover_report"};
    app.add_option("--urdf", urdf, "robot URDF")->required();
    app.add_option("--srdf", srdf, "robot SRDF (optional)");
    app.add_option("--package", packageFlags, "NAME=DIR for package:// paths (repeatable)");
    app.add_option("--samples", samples, "volume samples per axis and body")->check(CLI::Range(8, 400));
    CLI11_PARSE(app, argc, argv);
    try
    {
        ompl_mgs::PackageResolver packages;
        for (const std::string& flag : packageFlags)
        {
            const std::size_t eq = flag.find('=');
            if (eq == std::string::npos)
                throw ompl_mgs::InputError("--package", "expected NAME=DIR, got '" + flag + "'");
            packages.addPackage(flag.substr(0, eq), flag.substr(eq + 1));
        }
        const auto begin = std::chrono::steady_clock::now();
        const auto robot = ompl_mgs::RobotModel::load(urdf, srdf, packages);
        const double loadSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        std::printf("%s: loaded in %.3f s (covers are built on first use, below)\n", urdf.c_str(),
                    loadSeconds);
        std::printf("%-20s %-34s %6s %6s %9s %9s %9s %9s %9s\n", "link", "method", "coarse", "fine",
                    "over_c mm", "over_f mm", "excess_c", "excess_f", "uncov_f");
        double body = 0.0, outsideCoarse = 0.0, outsideFine = 0.0, coverSeconds = 0.0;
        for (std::size_t link = 0; link < robot->linkCount(); ++link)
            for (std::size_t index = 0; index < robot->collisionGeometry(link).size(); ++index)
            {
                const ompl_mgs::LinkGeometry& shape = robot->collisionGeometry(link)[index];
                const ompl_mgs::BodyCover& cover = robot->cover(link, index);
                const auto started = std::chrono::steady_clock::now();
                ompl_mgs::computeBodyCover(*shape.geometry);  // again, to time it
                coverSeconds +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                const auto coarse = ompl_mgs::measureCoverVolume(cover, *shape.geometry, false, samples);
                const auto fine = ompl_mgs::measureCoverVolume(cover, *shape.geometry, true, samples);
                body += fine.body;
                outsideCoarse += coarse.coverOutside;
                outsideFine += fine.coverOutside;
                std::printf("%-20s %-34s %6zu %6zu %9.2f %9.2f %8.1f%% %8.1f%% %8.2f%%\n",
                            robot->linkName(link).c_str(), cover.method.c_str(), cover.coarse.size(),
                            cover.fine.size(), 1e3 * cover.coarseOvershoot, 1e3 * cover.fineOvershoot,
                            100.0 * coarse.excess(), 100.0 * fine.excess(),
                            fine.body > 0.0 ? 100.0 * fine.bodyUncovered / fine.body : 0.0);
            }
        std::printf("computing the covers took %.3f s of the load\n", coverSeconds);
        if (body > 0.0)
            std::printf("all bodies: volume excess %.1f%% (coarse), %.1f%% (fine) of %.4f m^3\n",
                        100.0 * outsideCoarse / body, 100.0 * outsideFine / body, body);
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << e.what() << '\n';
        return 2;
    }
    return 0;
}
