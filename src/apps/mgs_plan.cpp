// mgs_plan: plans (or checks) one query given as a robot (URDF + SRDF), a MoveIt scene and a MoveIt request.
//
//   mgs_plan --urdf FILE [--srdf FILE] [--package NAME=DIR]... [--group NAME]
//            --scene S.yaml --request R.yaml --check
//   mgs_plan ... --scene S.yaml --request R.yaml --planner NAME --time SECONDS [--param KEY=VALUE]...
//            [--simplify] [--json OUT.json] [--end-effector LINK] [--valid-segment-count-factor K]
//            [--view OUT.html] [--state-check covers|fcl] [--motion-check certified|sampled]
//   mgs_plan ... --scene S.yaml [--request R.yaml] --view OUT.html --view-from PLAN.json   (a saved plan)
//
// Flow: flags -> ProblemContext (robot + scene + request) -> one mode. Modes:
//   --check   prints one line per state of the request (start, then each goal):
//             "start valid", "goal 0 invalid: panda_link5 <-> shelf", "goal 1 invalid: joint j out of
//             limits", "goal 2 pose goal (not checked)"; exit 0 when all are valid, 1 when any is invalid.
//   planning  (the default) plans with a planner of the registry (MGS unless --planner says otherwise),
//             prints a one-line summary and, with --json, writes status, planner, planning time, joint
//             names, the path's states, its length, the checking modes and the planner's counters; exit 0 on
//             an exact solution, 1 on none.
// Bad input exits 2 with one line on stderr (docs/bad_input.md): files that are not regular or too large,
// times and paddings out of range, planner parameters that do not fit their declared type and range, a --json
// file that cannot be written in full.

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputLimits.h>
#include <ompl_mgs/path/SeededPathSimplifier.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/PoseGoal.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>
#include <ompl_mgs/setup/PlannerParameters.h>
#include <ompl_mgs/setup/RobotPlannerSetup.h>
#include <ompl_mgs/view/PlanView.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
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

    /// The shortcutting's random draws (--simplify): fixed, so that a query's shortcut path never varies.
    constexpr std::uint32_t SIMPLIFIER_SEED = 1;

    /// The flags, before they are checked.
    struct Options
    {
        ompl_mgs::ProblemFiles files;
        std::vector<std::string> packages;  ///< NAME=DIR
        bool check{false};
        std::string planner{"MGS"};
        std::optional<double> time;       ///< none: the request's allowed_planning_time, else 5 s
        std::vector<std::string> params;  ///< KEY=VALUE, the planner's declareParam names
        bool simplify{false};
        std::optional<std::string> json;
        std::string endEffector;
        std::string view;      ///< the plan view page (docs/viewer.md)
        std::string viewFrom;  ///< a saved --json plan to view instead of planning
        unsigned int validSegmentCountFactor{ompl_mgs::DEFAULT_VALID_SEGMENT_COUNT_FACTOR};
        std::string stateCheck{"covers"};      ///< --state-check (ValidityOptions.h)
        std::string motionCheck{"certified"};  ///< --motion-check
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
        const auto report = [&](const std::string& label, const ompl::base::State* state)
        {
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
            if (nextJointGoal < context.jointGoalIndices.size() &&
                context.jointGoalIndices[nextJointGoal] == i)
                report(label, context.jointGoals[nextJointGoal++].get());
            else
                std::cout << label << " pose goal (not checked)\n";
        }
        std::cout.flush();
        return allValid ? ExitValid : ExitInvalid;
    }

    /// A JSON string literal (names and messages may hold quotes or control characters).
    std::string quoted(const std::string& text)
    {
        std::ostringstream out;
        out << '"';
        for (const char c : text)
        {
            if (c == '"' || c == '\\')
                out << '\\' << c;
            else if (static_cast<unsigned char>(c) < 0x20)
                out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
                    << std::dec;
            else
                out << c;
        }
        out << '"';
        return out.str();
    }

    /// A JSON number; non-finite values have no JSON form and become null.
    std::string number(double value)
    {
        if (!std::isfinite(value))
            return "null";
        std::ostringstream out;
        out << std::setprecision(17) << value;
        return out.str();
    }

    struct PlanOutcome
    {
        ompl::base::PlannerStatus status;
        double seconds{0.0};
        std::shared_ptr<ompl::geometric::PathGeometric> path;  ///< null when there is no solution
        std::map<std::string, std::string> counters;           ///< the planner's PlannerData properties
        ompl_mgs::CheckerCounters checker;                     ///< the validity checker's, during solve()
    };

    /// OMPL 1.5's PlannerStatus::asString says "Unknown status" for ABORT, which our lattice planners return
    /// when they stop at max_nodes or (before OMPL 1.6's INFEASIBLE) have searched the whole lattice.
    std::string statusName(const ompl::base::PlannerStatus& status)
    {
        if (status == ompl::base::PlannerStatus::ABORT)
            return "Aborted (the node cap, or the whole lattice searched; the planner's warning says which)";
        return status.asString();
    }

    void writeJson(const std::string& file, const Options& options, const ompl_mgs::ProblemContext& context,
                   const ompl::base::Planner& planner, const PlanOutcome& outcome)
    {
        std::ofstream out(file);
        if (!out)
            throw ompl_mgs::InputError(file,
                                       "cannot write the --json file: " + std::string(std::strerror(errno)));
        out << "{\n  \"status\": " << quoted(statusName(outcome.status)) << ",\n  \"exact\": "
            << (outcome.status == ompl::base::PlannerStatus::EXACT_SOLUTION ? "true" : "false")
            << ",\n  \"planner\": " << quoted(planner.getName())
            << ",\n  \"planning_time\": " << number(outcome.seconds)
            << ",\n  \"simplified\": " << (options.simplify ? "true" : "false")
            << ",\n  \"state_check\": " << quoted(ompl_mgs::toString(context.validity.states))
            << ",\n  \"motion_check\": "
            << quoted(ompl_mgs::toString(context.validity.motions))
            // What the state space was set to, not what was asked: shows the shared set-up reached it.
            << ",\n  \"valid_segment_count_factor\": "
            << context.si->getStateSpace()->getValidSegmentCountFactor()
            << ",\n  \"group\": " << quoted(context.group.name) << ",\n  \"joint_names\": [";
        // The group's variables (what a path state holds), not its joints: chains include fixed joints.
        for (std::size_t i = 0; i < context.group.variables.size(); ++i)
            out << (i ? ", " : "")
                << quoted(
                       context.robot->variableNames()[static_cast<std::size_t>(context.group.variables[i])]);
        out << "],\n  \"length\": " << (outcome.path ? number(outcome.path->length()) : "null")
            << ",\n  \"path\": [";
        if (outcome.path)
        {
            std::vector<double> values;
            for (std::size_t i = 0; i < outcome.path->getStateCount(); ++i)
            {
                context.space->copyToReals(values, outcome.path->getState(i));
                out << (i ? ",\n    [" : "\n    [");
                for (std::size_t k = 0; k < values.size(); ++k)
                    out << (k ? ", " : "") << number(values[k]);
                out << "]";
            }
            out << (outcome.path->getStateCount() ? "\n  " : "");
        }
        out << "],\n  \"counters\": {";
        bool first = true;
        for (const auto& [key, value] : outcome.counters)
        {
            out << (first ? "\n    " : ",\n    ") << quoted(key) << ": " << quoted(value);
            first = false;
        }
        // What the validity checker's levels decided during the solve (docs/scene.md, "Counters").
        const ompl_mgs::CheckerCounters& c = outcome.checker;
        out << (first ? "" : "\n  ") << "},\n  \"checker\": {";
        const std::pair<const char*, std::uint64_t> checkerCounts[] = {
            {"states", c.states},
            {"invalid_states", c.invalidStates},
            {"by_limits", c.byLimits},
            {"by_static", c.byStatic},
            {"cover_free", c.coverFree},
            {"cover_contact", c.coverContact},
            {"by_fcl", c.byFcl},
            {"fcl_pairs", c.fclPairs},
            {"motions", c.motions},
            {"invalid_motions", c.invalidMotions},
            {"motion_states", c.motionStates},
            {"certified_segments", c.certifiedSegments},
            {"finer_states", c.finerStates},
            {"uncertifiable", c.uncertifiable},
            {"exact_clearances", c.exactClearances}};
        first = true;
        for (const auto& [key, value] : checkerCounts)
        {
            out << (first ? "\n    " : ",\n    ") << quoted(key) << ": " << value;
            first = false;
        }
        out << "\n  }\n}\n";
        // Buffered text reaches the file only when flushed: a full disk shows up there, or at close.
        out.flush();
        const bool written = static_cast<bool>(out);
        out.close();
        if (!written || out.fail())
            throw ompl_mgs::InputError(file, "cannot write the --json file in full (disk full?)");
    }

    /// Planning mode: one planner of the registry, configured for the robot, on the request.
    int runPlan(const Options& options, const ompl_mgs::ProblemContext& context)
    {
        std::vector<std::pair<std::string, std::string>> params;
        for (const std::string& setting : options.params)
            params.push_back(ompl_mgs::splitPlannerSetting(setting, "--param " + setting));
        ompl_mgs::RobotPlannerOptions robotOptions;
        robotOptions.endEffectorLink = options.endEffector;
        // The same set-up as mgs_benchmark's (OmplPlannerSetup.h).
        const ompl::base::PlannerPtr planner = ompl_mgs::makeRobotPlanner(
            ompl_mgs::PlannerRegistry::withDefaults(), options.planner, context.si, &context, robotOptions,
            params,
            [](const std::string& key, const std::string& value) { return "--param " + key + "=" + value; });
        if (!options.view.empty())
            ompl_mgs::prepareForView(*planner);
        planner->setProblemDefinition(context.makeProblemDefinition(ompl_mgs::makePoseGoalFactory()));
        planner->setup();

        const double seconds = options.time ? *options.time
                               : context.request.allowedPlanningTime > 0.0
                                   ? context.request.allowedPlanningTime
                                   : 5.0;
        PlanOutcome outcome;
        context.checker->resetCounters();  // the start and goal checks above are not the planner's
        const ompl::time::point started = ompl::time::now();
        outcome.status = planner->solve(seconds);
        outcome.seconds = ompl::time::seconds(ompl::time::now() - started);

        const auto& pdef = planner->getProblemDefinition();
        if (pdef->hasSolution())
        {
            outcome.path = std::make_shared<ompl::geometric::PathGeometric>(
                *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            if (options.simplify)
                // A fixed seed and no time limit: the same inputs give the same shortcut path on any load.
                ompl_mgs::SeededPathSimplifier(context.si, pdef->getGoal(), SIMPLIFIER_SEED)
                    .simplifyDeterministically(*outcome.path);
        }
        outcome.checker = context.checker->counters();
        ompl::base::PlannerData data(context.si);
        planner->getPlannerData(data);
        outcome.counters = data.properties;

        std::cout << planner->getName() << ": " << statusName(outcome.status) << " in " << std::fixed
                  << std::setprecision(3) << outcome.seconds << " s";
        if (outcome.path)
            std::cout << ", " << outcome.path->getStateCount() << " states, length "
                      << outcome.path->length();
        for (const char* key : {"expansions INTEGER", "state_checks INTEGER", "motion_checks INTEGER"})
        {
            const auto it = outcome.counters.find(key);
            if (it != outcome.counters.end())
                std::cout << ", " << std::string(key, std::string(key).find(' ')) << " " << it->second;
        }
        std::cout << std::endl;
        if (options.json)
            writeJson(*options.json, options, context, *planner, outcome);
        if (!options.view.empty())
        {
            const bool exact = outcome.status == ompl::base::PlannerStatus::EXACT_SOLUTION;
            ompl_mgs::writePlanViewPage(
                options.view, ompl_mgs::makePlanView(context, *planner,
                                                     {statusName(outcome.status), exact, outcome.path.get()},
                                                     {options.endEffector}));
        }
        return outcome.status == ompl::base::PlannerStatus::EXACT_SOLUTION ? ExitValid : ExitInvalid;
    }

    /// @throws InputError(file, what + ": no folder '...'") when file's folder does not exist
    void requireFolder(const std::string& file, const std::string& what)
    {
        const std::filesystem::path folder = std::filesystem::path(file).parent_path();
        std::error_code ec;
        if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
            throw ompl_mgs::InputError(file, what + ": no folder '" + folder.string() + "'");
    }

    /// Numbers and names no run can use, refused before anything is loaded; the checking modes.
    void checkOptions(Options& options)
    {
        if (options.time)
            ompl_mgs::checkedPlanningTime(*options.time, "--time");
        ompl_mgs::checkedPadding(options.files.padding, "--padding");
        options.files.validity = {ompl_mgs::parseStateCheck(options.stateCheck, "--state-check"),
                                  ompl_mgs::parseMotionCheck(options.motionCheck, "--motion-check")};
        if (options.json && options.json->empty())
            throw ompl_mgs::InputError("--json", "empty file name");
        // Found out after planning, a missing folder would cost the plan.
        if (options.json)
            requireFolder(*options.json, "cannot write the --json file");
        if (!options.view.empty())
            requireFolder(options.view, "cannot write the plan view (--view)");
    }

    int run(Options& options)
    {
        checkOptions(options);
        addPackages(options);
        // Declared before the context: its space refers to them (OmplPlannerSetup.h).
        ompl_mgs::ReplacedProjections replacedProjections;
        const auto context = ompl_mgs::ProblemContext::load(options.files);
        ompl_mgs::applyValidSegmentCountFactor(*context, options.validSegmentCountFactor, replacedProjections,
                                               "--valid-segment-count-factor");
        if (options.check)
            return runCheck(*context);
        if (!options.viewFrom.empty())
        {
            if (options.view.empty())
                throw ompl_mgs::InputError("--view-from", "needs --view OUT.html");
            ompl_mgs::writePlanViewPage(
                options.view, ompl_mgs::makeSavedPlanView(*context, options.viewFrom, {options.endEffector}));
            return ExitValid;
        }
        if (options.files.request.empty())
            throw ompl_mgs::InputError("mgs_plan", "planning needs --request");
        return runPlan(options, *context);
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
    app.add_option("--padding", options.files.padding,
                   "metres the moving links grow by against the world (planning and --check; default 0)");
    app.add_option(
        "--state-check", options.stateCheck,
        "who decides a state: covers (sphere covers, FCL for what they leave open; default) or fcl");
    app.add_option(
        "--motion-check", options.motionCheck,
        "what a valid motion means: certified (every state; default) or sampled (the resolution's)");
    app.add_flag("--check", options.check, "check the start and goal states and exit");
    app.add_option("--planner", options.planner, "planner name (MGS, WAStar, FocalSearch, RRTConnect, ...)");
    app.add_option("--time", options.time, "time limit in seconds (default: the request's, else 5)");
    app.add_option("--param", options.params, "planner parameter KEY=VALUE (repeatable)");
    app.add_flag(
        "--simplify", options.simplify,
        "shortcut the path (OMPL's PathSimplifier steps, seeded and without random repair: deterministic)");
    app.add_option("--json", options.json, "write the result as JSON to this file");
    app.add_option("--end-effector", options.endEffector, "end-effector link (default: the group's tip)");
    app.add_option("--view", options.view, "write the plan view (one HTML page: scene, robot, path, search)");
    app.add_option("--view-from", options.viewFrom,
                   "with --view: view this saved --json plan instead of planning");
    app.add_option(
        "--valid-segment-count-factor", options.validSegmentCountFactor,
        "motions checked in K times longer segments of K steps each, as mgs_benchmark does (default 8)");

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
        // OMPL's own info and debug lines would come between our output lines (and before a bad-input line).
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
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
