// mgs_benchmark: runs a benchmark configuration (MGS against OMPL's planners) through ompl::tools::Benchmark,
// one OMPL log per query, then OMPL's SQLite database and plots. See docs/benchmark.md.

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/BenchmarkSession.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/PoseGoal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv)
{
    CLI::App app{
        "Benchmarks MGS and OMPL planners on the queries of a configuration file (docs/benchmark.md)."};
    std::string configPath;
    ompl_mgs::SessionOptions options;
    double timeLimit = 0.0;
    unsigned int runs = 0;
    std::string planners;
    std::string shard;
    bool noResume = false;
    bool noStatistics = false;
    app.add_option("CONFIG", configPath, "benchmark configuration (YAML)")->required();
    app.add_option("--out", options.output, "output folder (replaces the configuration's)");
    auto* timeOption = app.add_option("--time", timeLimit, "time limit per run, seconds");
    auto* runsOption = app.add_option("--runs", runs, "runs per planner and query");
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
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        if (e.get_exit_code() == 0)
            return app.exit(e);  // --help
        // Bad options are bad input like a bad configuration: one line, status 2.
        std::cerr << "mgs_benchmark: " << e.what() << std::endl;
        return 2;
    }

    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl_mgs::BenchmarkConfig config = ompl_mgs::loadBenchmarkConfig(configPath);
        if (config.seed != 0)
            ompl::RNG::setSeed(config.seed);  // before any planner exists, as OMPL requires
        if (*timeOption)
            options.timeLimit = timeLimit;
        if (*runsOption)
            options.runs = runs;
        if (!planners.empty())
            for (std::size_t begin = 0; begin <= planners.size();)
            {
                const std::size_t end = std::min(planners.find(',', begin), planners.size());
                if (end > begin)
                    options.planners.push_back(planners.substr(begin, end - begin));
                begin = end + 1;
            }
        if (!shard.empty())
            options.shard = ompl_mgs::Shard::parse(shard, "--shard");
        options.resume = !noResume;
        options.statistics = !noStatistics;

        ompl_mgs::PlannerRegistry registry = ompl_mgs::PlannerRegistry::withDefaults();
        if (!registry.contains("MGS"))
            registry.add("MGS", [](const ompl::base::SpaceInformationPtr& si)
                         { return std::make_shared<ompl_mgs::MGS>(si); });
        ompl_mgs::BenchmarkSession session(std::move(config), std::move(options), std::move(registry),
                                           ompl_mgs::makePoseGoalFactory());
        std::cerr << "mgs_benchmark: " << session.queries().size() << " queries x "
                  << session.config().planners.size() << " planners x " << session.config().runs << " runs, "
                  << session.config().timeLimit << " s each -> " << session.outputFolder() << std::endl;
        const ompl_mgs::SessionSummary summary = session.run(std::cerr, isatty(fileno(stderr)) != 0);
        std::cerr << "mgs_benchmark: " << summary.ran << " queries run, " << summary.skipped
                  << " skipped (logs existed)";
        if (summary.invalidPerturbations > 0)
            std::cerr << ", " << summary.invalidPerturbations << " perturbed copies without a valid draw";
        std::cerr << std::endl;
        std::cout << "logs: " << summary.outputFolder << "/logs" << std::endl;
        if (!noStatistics)
        {
            if (summary.statisticsStatus != 0)
            {
                std::cerr << "mgs_benchmark: ompl_benchmark_statistics failed (status "
                          << summary.statisticsStatus << "), see " << summary.outputFolder
                          << "/statistics.log" << std::endl;
                return 1;
            }
            if (!summary.database.empty())
                std::cout << "database: " << summary.database << std::endl;
            if (!summary.plots.empty())
                std::cout << "plots: " << summary.plots << std::endl;
        }
        return 0;
    }
    catch (const ompl_mgs::InputError& e)
    {
        std::cerr << "mgs_benchmark: " << e.what() << std::endl;
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "mgs_benchmark: error: " << e.what() << std::endl;
        return 1;
    }
}
