// mgs_plan: plans (or checks) one query given as a robot (URDF + SRDF), a MoveIt scene and a MoveIt request.
//
//   mgs_plan --urdf FILE [--srdf FILE] [--package NAME=DIR]... [--group NAME]
//            --scene S.yaml --request R.yaml --check
//
// Flow: flags -> ProblemContext (robot + scene + request) -> one mode. Modes:
//   --check   prints one line per state of the request (start, then each goal):
//             "start valid", "goal 0 invalid: panda_link5 <-> shelf", "goal 1 invalid: joint j out of limits",
//             "goal 2 pose goal (not checked)"; exit 0 when all are valid, 1 when any is invalid.
// Bad input exits 2 with one line on stderr.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace
{
    enum ExitCode
    {
        ExitValid = 0,
        ExitInvalid = 1,
        ExitBadInput = 2
    };

    /// The flags, before they are checked.
    struct Options
    {
        ompl_mgs::ProblemFiles files;
        std::vector<std::string> packages;  ///< NAME=DIR
        bool check{false};
    };

    /// Messages go out on one line, whatever the libraries put in them.
    std::string oneLine(std::string text)
    {
        for (char& c : text)
            if (c == '\n' || c == '\r')
                c = ' ';
        return text;
    }

    void addPackages(Options& options)
    {
        for (const std::string& spec : options.packages)
        {
            const std::size_t equals = spec.find('=');
            if (equals == std::string::npos || equals == 0 || equals + 1 == spec.size())
                throw ompl_mgs::InputError("--package", "expected NAME=DIR, got '" + spec + "'");
            options.files.packages.emplace_back(spec.substr(0, equals), spec.substr(equals + 1));
        }
    }

    /// --check: the start and every joint goal through the validity checker.
    int runCheck(const ompl_mgs::ProblemContext& context)
    {
        bool allValid = true;
        const auto report = [&](const std::string& label, const ompl::base::State* state) {
            const auto reason = context.checker->explainInvalid(state);
            if (reason)
                std::cout << label << " invalid: " << *reason << '\n';
            else
                std::cout << label << " valid\n";
            allValid = allValid && !reason;
        };
        report("start", context.start.get());
        std::size_t nextJointGoal = 0;
        for (std::size_t i = 0; i < context.request.goals.size(); ++i)
        {
            const std::string label = "goal " + std::to_string(i);
            if (nextJointGoal < context.jointGoalIndices.size() && context.jointGoalIndices[nextJointGoal] == i)
                report(label, context.jointGoals[nextJointGoal++].get());
            else
                std::cout << label << " pose goal (not checked)\n";
        }
        std::cout.flush();
        return allValid ? ExitValid : ExitInvalid;
    }

    int run(Options& options)
    {
        addPackages(options);
        const auto context = ompl_mgs::ProblemContext::load(options.files);
        if (options.check)
            return runCheck(*context);
        // Planning mode goes here (the lead adds it); until then a mode is required.
        throw ompl_mgs::InputError("mgs_plan", "no mode given (use --check)");
    }
}  // namespace

int main(int argc, char** argv)
{
    Options options;
    CLI::App app{"Plans or checks one motion planning query (URDF/SRDF robot, MoveIt scene and request YAML)",
                 "mgs_plan"};
    app.add_option("--urdf", options.files.urdf, "robot URDF file")->required();
    app.add_option("--srdf", options.files.srdf, "robot SRDF file (groups, disabled collision pairs)");
    app.add_option("--package", options.packages, "where package://NAME/ points: NAME=DIR (repeatable)");
    app.add_option("--group", options.files.group, "planning group (default: the request's group_name)");
    app.add_option("--scene", options.files.scene, "MoveIt PlanningScene YAML");
    app.add_option("--request", options.files.request, "MoveIt MotionPlanRequest YAML");
    app.add_option("--resolution", options.files.motionResolution,
                   "longest joint-space step checked as one (radians; default 1 degree)");
    app.add_flag("--check", options.check, "check the start and goal states and exit");

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp&)
    {
        std::cout << app.help();
        return ExitValid;
    }
    catch (const CLI::ParseError& e)
    {
        std::cerr << "mgs_plan: " << oneLine(e.what()) << '\n';
        return ExitBadInput;
    }

    try
    {
        return run(options);
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << oneLine(e.what()) << '\n';
    }
    catch (const std::exception& e)
    {
        // Anything else thrown while loading is still a property of the input files.
        std::cerr << "mgs_plan: " << oneLine(e.what()) << '\n';
    }
    return ExitBadInput;
}
