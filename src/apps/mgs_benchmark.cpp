// mgs_benchmark: runs a benchmark configuration (MGS against OMPL's planners) through ompl::tools::Benchmark,
// one OMPL log per query, then OMPL's SQLite database and plots. See docs/benchmark.md; what it does with
// bad input: docs/bad_input.md.

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_mgs/CommaList.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/BenchmarkSession.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/PoseGoal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace
{
    /// Messages go out on one line, whatever the files put in them (a quoted YAML text may hold newlines).
    std::string oneLine(std::string text)
    {
        std::replace(text.begin(), text.end(), '\n', ' ');
        std::replace(text.begin(), text.end(), '\r', ' ');
        return text;
    }

    /// "A,B,C" as labels; an empty one ("A,,B", ",") is a typo, not "all".
    std::vector<std::string> plannerLabels(const std::string& list)
    {
        const std::vector<std::string> labels = ompl_mgs::splitCommaList(list);
        for (const std::string& label : labels)
            if (label.empty())
                throw ompl_mgs::InputError("--planners", "empty planner label in '" + list + "'");
        return labels;
    }

    /// The statistics step's failure as one line, and the exit status; 0 when it succeeded.
    int reportStatistics(const ompl_mgs::SessionSummary& summary)
    {
        const ompl_mgs::StatisticsOutcome& s = summary.statistics;
        const std::string log = summary.outputFolder + "/statistics.log";
        if (s.interrupt != 0)
        {
            std::cerr << "mgs_benchmark: interrupted (signal " << s.interrupt
                      << ") while ompl_benchmark_statistics ran; it was stopped, the logs are complete, the "
                         "database was not replaced: rerun to make it"
                      << std::endl;
            // Die of the signal, as the caller asked for (a shell sees the interruption).
            std::signal(s.interrupt, SIG_DFL);
            std::raise(s.interrupt);
            return 128 + s.interrupt;
        }
        if (s.timedOut)
        {
            std::cerr << "mgs_benchmark: ompl_benchmark_statistics did not finish in "
                      << summary.statisticsTimeLimit << " s and was stopped (see " << log
                      << "); the logs are complete: rerun with a larger --statistics-time-limit" << std::endl;
            return 1;
        }
        if (s.status != 0)
        {
            std::cerr << "mgs_benchmark: ompl_benchmark_statistics failed (status " << s.status << "), see "
                      << log << std::endl;
            return 1;
        }
        return 0;
    }
}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{
        "Benchmarks MGS and OMPL planners on the queries of a configuration file (docs/benchmark.md)."};
    std::string configPath;
    ompl_mgs::SessionOptions options;
    std::optional<std::string> planners;
    std::string shard;
    bool noResume = false;
    bool noStatistics = false;
    // Checked after parsing, so that an unknown option is what a command with both mistakes hears about.
    app.add_option("CONFIG", configPath, "benchmark configuration (YAML; required)");
    app.add_option("--out", options.output, "output folder (replaces the configuration's)");
    app.add_option("--time", options.timeLimit, "time limit per run, seconds");
    app.add_option("--runs", options.runs, "runs per planner and query");
    app.add_option("--planners", planners, "comma-separated planner labels to run (default: all)");
    app.add_option("--problems", options.problemsPerScenario,
                   "first N queries of each scenario (default: all)");
    app.add_option("--shard", shard, "I/N: run queries I, I+N, I+2N, ... (0 <= I < N)");
    app.add_flag("--no-resume", noResume, "run every query again even when its log exists");
    app.add_flag("--no-statistics", noStatistics, "do not make the database and plots at the end");
    app.add_option("--view", options.views,
                   "QUERY[,QUERY...]: also write the plan view of each planner's first run "
                   "on these queries (OUT/views/QUERY/PLANNER.html; run even when logged)")
        ->delimiter(',');
    app.add_option("--statistics-time-limit", options.statisticsTimeLimit,
                   "seconds ompl_benchmark_statistics may take (default: 300 + 2 per log)");
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        if (e.get_exit_code() == 0)
            return app.exit(e);  // --help
        // Bad options are bad input like a bad configuration: one line, status 2.
        std::cerr << "mgs_benchmark: " << oneLine(e.what()) << std::endl;
        return 2;
    }
    if (configPath.empty())
    {
        std::cerr << "mgs_benchmark: CONFIG is required (a benchmark configuration YAML; see --help)"
                  << std::endl;
        return 2;
    }

    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        if (planners)
            options.planners = plannerLabels(*planners);
        if (!shard.empty())
            options.shard = ompl_mgs::Shard::parse(shard, "--shard");
        options.resume = !noResume;
        options.statistics = !noStatistics;
        ompl_mgs::BenchmarkConfig config = ompl_mgs::loadBenchmarkConfig(configPath);
        if (config.seed != 0)
            ompl::RNG::setSeed(config.seed);  // before any planner exists, as OMPL requires

        ompl_mgs::PlannerRegistry registry = ompl_mgs::PlannerRegistry::withDefaults();
        if (!registry.contains("MGS"))
            registry.add("MGS", [](const ompl::base::SpaceInformationPtr& si)
                         { return std::make_shared<ompl_mgs::MGS>(si); });
        // Checks everything (options, files, robot, queries, planner parameters, the output folder) first:
        // bad input is one line on stderr, before anything else is printed.
        ompl_mgs::BenchmarkSession session(std::move(config), std::move(options), std::move(registry),
                                           ompl_mgs::makePoseGoalFactory());
        std::cerr << "mgs_benchmark: " << session.queries().size() << " queries x "
                  << session.config().planners.size() << " planners x " << session.config().runs << " runs, "
                  << session.config().timeLimit << " s each -> " << session.outputFolder() << std::endl;
        const ompl_mgs::SessionSummary summary = session.run(std::cerr, isatty(fileno(stderr)) != 0);
        std::cerr << "mgs_benchmark: " << summary.ran << " queries run, " << summary.skipped
                  << " skipped (logs existed)";
        if (!summary.rerunLogs.empty())
            std::cerr << ", " << summary.rerunLogs.size() << " run again (their logs were not complete)";
        if (summary.invalidPerturbations > 0)
            std::cerr << ", " << summary.invalidPerturbations << " perturbed copies without a valid draw";
        std::cerr << std::endl;
        std::cout << "logs: " << summary.outputFolder << "/logs" << std::endl;
        if (!noStatistics && summary.statisticsRan)
        {
            if (const int status = reportStatistics(summary); status != 0)
                return status;
            if (!summary.database.empty())
                std::cout << "database: " << summary.database << std::endl;
            if (!summary.plots.empty())
                std::cout << "plots: " << summary.plots << std::endl;
        }
        if (!summary.excludedLogs.empty())
        {
            std::cerr << "mgs_benchmark: " << summary.excludedLogs.size()
                      << " logs in the folder were not complete and are left out of the database (first: "
                      << summary.excludedLogs.front().first << ": " << summary.excludedLogs.front().second
                      << ")" << std::endl;
            return 1;
        }
        return 0;
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << "mgs_benchmark: " << oneLine(e.what()) << std::endl;
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "mgs_benchmark: error: " << oneLine(e.what()) << std::endl;
        return 1;
    }
}
