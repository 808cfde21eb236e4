#pragma once
// The run properties mgs_benchmark adds to OMPL's after every run (Benchmark's post-run event), measured on
// the path the problem definition holds then: after Benchmark's simplification (shortcutting), the same for
// every planner. Runs without an exact solution get none of them (NULL in the database).
//   paper_cost REAL            L + 0.1 V + 0.01 A (PathCost.h), on the trapezoidal time parameterisation
//   path_length_joint REAL     L
//   velocity_sum REAL          V
//   acceleration_sum REAL      A
//   trajectory_duration REAL   seconds, of the time-parameterised trajectory
//   path_valid_fine BOOLEAN    every motion valid at 4x the space's resolution (PathRecheck.h), against
//                              the real obstacles when planning used padding (recheckSpace)
// The planner's own counters (expansions, sub-graphs, ...) need nothing here: OMPL's Benchmark copies every
// PlannerData property the planner reports into the run before this event.

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_mgs/path/TimeParameterization.h>

namespace ompl_mgs
{
    namespace runprop
    {
        constexpr const char* PAPER_COST = "paper_cost REAL";
        constexpr const char* PATH_LENGTH = "path_length_joint REAL";
        constexpr const char* VELOCITY_SUM = "velocity_sum REAL";
        constexpr const char* ACCELERATION_SUM = "acceleration_sum REAL";
        constexpr const char* DURATION = "trajectory_duration REAL";
        constexpr const char* VALID_FINE = "path_valid_fine BOOLEAN";
    }  // namespace runprop

    struct PathMeasurement
    {
        JointLimits limits;
        double dt{0.1};                 ///< sampling step of V and A
        unsigned int recheckFactor{4};  ///< resolution factor of the fine re-check
        /// The space the re-check runs in: the same query and segment settings without padding (the real
        /// link shapes); null = the planning space.
        ompl::base::SpaceInformationPtr recheckSpace;
    };

    /// Adds the properties above to `run` when `setup` holds an exact solution path.
    void addPathProperties(const ompl::geometric::SimpleSetup& setup, const PathMeasurement& measurement,
                           ompl::tools::Benchmark::RunProperties& run);
}  // namespace ompl_mgs
