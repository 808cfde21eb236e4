#pragma once
// One benchmark experiment: one query, every planner, through ompl::tools::Benchmark with a SimpleSetup of
// its own. Benchmark's simplification (shortcutting, seeded by the query: SeededPathSimplifier) is applied to
// every planner alike; the post-run event
// adds the properties of RunProperties.h; the log comes back as text, for LogStore to write.

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/RunProperties.h>

#include <functional>
#include <string>
#include <tuple>
#include <vector>

namespace ompl_mgs
{
    /// Makes a configured planner for a configuration entry (registry name, parameters) on si.
    using PlannerFactory = std::function<ompl::base::PlannerPtr(const PlannerSpec& spec,
                                                                const ompl::base::SpaceInformationPtr& si)>;

    struct ExperimentSpec
    {
        std::string name;  ///< experiment name (also the log file name)
        /// Experiment columns of the database: (name, SQL type, value), e.g. ("scenario", "TEXT", "shelf").
        std::vector<std::tuple<std::string, std::string, std::string>> parameters;
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr problem;
        std::vector<PlannerSpec> planners;
        double timeLimit{5.0};
        unsigned int runs{5};
        double maxMemoryMb{4096.0};
        bool simplify{true};
        PathMeasurement measurement;
        /// When set, every run gets a goal of its own from it (before the run): goals that keep state between
        /// samples (pose goals solving IK from a seeded sequence) then hand every planner the same sequence.
        std::function<ompl::base::GoalPtr()> freshGoal;
        /// Seeds the shortcutting of every run (SeededPathSimplifier); "" = name. Perturbed copies use their
        /// base query's name, so that the copies differ only by their start and goal.
        std::string simplifierSeedName;
        /// Called after every run, once its path is shortcut, with the planner and the problem that holds
        /// the path (mgs_benchmark --view writes plan views from it); unset = nothing.
        std::function<void(const ompl::base::Planner& planner, const ompl::base::ProblemDefinition& problem)>
            afterRun;
    };

    /// Runs the experiment and returns its OMPL log (the text saveResultsToStream writes). Every planner is
    /// named by its label (the log says geometric_<label>). @throws std::runtime_error when OMPL makes none
    std::string runExperiment(const ExperimentSpec& spec, const PlannerFactory& factory);
}  // namespace ompl_mgs
