#pragma once
// A whole benchmark as mgs_benchmark runs it: the configuration with the command line's overrides, the query
// list (selection, perturbed copies, shard), one experiment and one log per query (skipping finished ones
// when resuming), progress on a stream, and at the end OMPL's database and plots over every log in the
// folder.

#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/LogStore.h>
#include <ompl_mgs/benchmark/QuerySet.h>
#include <ompl_mgs/benchmark/StatisticsDatabase.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// What the command line can change.
    struct SessionOptions
    {
        std::optional<std::string> output;                 ///< replaces the configuration's output folder
        std::optional<double> timeLimit;                   ///< seconds per run
        std::optional<unsigned int> runs;                  ///< runs per planner and query
        std::optional<std::vector<std::string>> planners;  ///< labels to keep (none: all)
        std::optional<unsigned int> problemsPerScenario;   ///< first N queries of each scenario (none: all)
        Shard shard;
        bool resume{true};      ///< skip queries whose log exists and is complete
        bool statistics{true};  ///< make the database and plots at the end
        /// Queries (experiment names) whose runs also write plan views, OUTPUT/views/QUERY/PLANNER.html;
        /// they run even when their log exists.
        std::vector<std::string> views;
        /// Seconds ompl_benchmark_statistics may take (none: defaultStatisticsTimeLimit of the log count).
        std::optional<double> statisticsTimeLimit;
        StatisticsTool statisticsTool;
    };

    struct SessionSummary
    {
        unsigned int queries{0};  ///< in this shard
        unsigned int ran{0};
        unsigned int skipped{0};               ///< complete logs that existed
        unsigned int invalidPerturbations{0};  ///< perturbed copies without a valid draw (no log)
        /// Logs found incomplete (file set aside as, problem): of this session's queries (run again), and
        /// found in the folder at the statistics step (left out of the database).
        std::vector<std::pair<std::string, std::string>> rerunLogs;
        std::vector<std::pair<std::string, std::string>> excludedLogs;
        std::string outputFolder;
        std::string database;  ///< "" when statistics were off or failed
        std::string plots;     ///< the PDF, "" when not made
        bool statisticsRan{false};
        double statisticsTimeLimit{0.0};
        StatisticsOutcome statistics;
    };

    class BenchmarkSession
    {
      public:
        /// Applies the options and checks everything a run needs before any run starts: the options, the
        /// planners against the registry, every scene and request, the robot and its group, every query's
        /// problem against the robot, every planner's parameters, and the output folder (it must be writable;
        /// its lock is taken here and held while the session lives).
        /// @throws InputError naming the configuration field, the file or the option at fault
        BenchmarkSession(BenchmarkConfig config, SessionOptions options, PlannerRegistry registry,
                         ProblemContext::PoseGoalFactory poseGoals = {});
        ~BenchmarkSession();

        const BenchmarkConfig& config() const { return config_; }
        /// The queries this session runs (after selection, perturbed copies and shard), in order.
        const std::vector<QuerySpec>& queries() const { return queries_; }
        const std::string& outputFolder() const { return output_; }

        /// Runs every query not yet logged, then the statistics. Progress goes to `progress`.
        /// @throws InputError for a scene or request at fault, std::runtime_error when a log cannot be
        /// written
        SessionSummary run(std::ostream& progress, bool terminal);

      private:
        /// The planner of spec, configured for context's robot and scene when given, then given spec's
        /// parameters (OmplPlannerSetup.h: the same set-up as mgs_plan's).
        ompl::base::PlannerPtr makePlanner(const PlannerSpec& spec, const ompl::base::SpaceInformationPtr& si,
                                           const ProblemContext* context) const;
        /// Builds the context of every base query and every planner on the first, so that a fault in any of
        /// them stops the benchmark before it starts.
        void checkQueriesAndPlanners(const std::vector<QuerySpec>& base) const;
        std::shared_ptr<ProblemContext> buildContext(const QuerySpec& query, double padding) const;

        BenchmarkConfig config_;
        SessionOptions options_;
        PlannerRegistry registry_;
        ProblemContext::PoseGoalFactory poseGoals_;
        std::vector<QuerySpec> queries_;
        std::string output_;
        PackageResolver packages_;
        std::shared_ptr<const RobotModel> robot_;
        std::unique_ptr<LogStore> store_;
    };
}  // namespace ompl_mgs
