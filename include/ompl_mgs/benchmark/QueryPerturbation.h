#pragma once
// Perturbed copies of a query for the consistency study: the start state and every joint goal state moved by
// independent uniform noise in [-size, size] on each group variable (pose goals stay as they are). Only
// valid copies are used: a draw that leaves the bounds or collides is drawn again, up to `attempts` times.
// The noise of copy k of a query comes from its own generator seeded by (seed, query name, k), so a copy is
// the same whatever else runs, on whichever machine or shard.

#include <ompl/base/ProblemDefinition.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>

#include <cstdint>
#include <string>

namespace ompl_mgs
{
    /// The seed of copy `copy` of the query named `queryName` (a fixed mix of the three, no std::hash).
    std::uint64_t perturbationSeed(std::uint64_t seed, const std::string& queryName, unsigned int copy);

    /// A problem definition like `base` (its space information, optimization objective, same goal type)
    /// with the start and joint goal states perturbed; nullptr when no valid copy was found in
    /// spec.attempts draws. `base` must hold one start state and a GoalState, a GoalStates, or another goal
    /// (kept unchanged).
    ompl::base::ProblemDefinitionPtr perturbedProblem(const ompl::base::ProblemDefinitionPtr& base,
                                                      const PerturbationSpec& spec,
                                                      const std::string& queryName, unsigned int copy);
}  // namespace ompl_mgs
