#pragma once
// A whole benchmark as mgs_benchmark runs it: the configuration with the command line's overrides, the query
// list (selection, perturbed copies, shard), one experiment and one log per query (skipping finished ones
// when resuming), progress on a stream, and at the end OMPL's database and plots over every log in the
// folder.

#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/QuerySet.h>
#include <ompl_mgs/benchmark/StatisticsDatabase.h>
#include <ompl_mgs/planners/PlannerRegistry.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_mgs
{
    /// What the command line can change.
    struct SessionOptions
    {
        std::string output;                   ///< replaces the configuration's output folder when not empty
        std::optional<double> timeLimit;      ///< seconds per run
        std::optional<unsigned int> runs;     ///< runs per planner and query
        std::vector<std::string> planners;    ///< labels to keep (empty keeps all)
        unsigned int problemsPerScenario{0};  ///< first N queries of each scenario (0 = all)
        Shard shard;
        bool resume{true};      ///< skip queries whose log exists
        bool statistics{true};  ///< make the database and plots at the end
        /// Queries (experiment names) whose runs also write plan views, OUTPUT/views/QUERY/PLANNER.html;
        /// they run even when their log exists.
        std::vector<std::string> views;
        StatisticsTool statisticsTool;
    };

    struct SessionSummary
    {
        unsigned int queries{0};  ///< in this shard
        unsigned int ran{0};
        unsigned int skipped{0};               ///< logs that existed
        unsigned int invalidPerturbations{0};  ///< perturbed copies without a valid draw (no log)
        std::string outputFolder;
        std::string database;     ///< "" when statistics were off or failed
        std::string plots;        ///< the PDF, "" when not made
        int statisticsStatus{0};  ///< exit status of ompl_benchmark_statistics
    };

    class BenchmarkSession
    {
      public:
        /// Applies the options and checks them and the planners against the registry.
        /// @throws InputError naming the configuration field or the option at fault
        BenchmarkSession(BenchmarkConfig config, SessionOptions options, PlannerRegistry registry,
                         ProblemContext::PoseGoalFactory poseGoals = {});

        const BenchmarkConfig& config() const { return config_; }
        /// The queries this session runs (after selection, perturbed copies and shard), in order.
        const std::vector<QuerySpec>& queries() const { return queries_; }
        const std::string& outputFolder() const { return output_; }

        /// Runs every query not yet logged, then the statistics. Progress goes to `progress`.
        /// @throws InputError for a scene or request at fault, std::runtime_error when a log cannot be
        /// written
        SessionSummary run(std::ostream& progress, bool terminal);

      private:
        /// The planner of spec, configured for context's robot and scene when given (RobotPlannerSetup.h), then
        /// given spec's parameters (so that they override what the robot setup chose, e.g. root_selection).
        ompl::base::PlannerPtr makePlanner(const PlannerSpec& spec, const ompl::base::SpaceInformationPtr& si,
                                           const ProblemContext* context) const;

        BenchmarkConfig config_;
        SessionOptions options_;
        PlannerRegistry registry_;
        ProblemContext::PoseGoalFactory poseGoals_;
        std::vector<QuerySpec> queries_;
        std::string output_;
    };
}  // namespace ompl_mgs
