#pragma once
// OMPL's PathSimplifier with a seed of our own. The shortcutting and vertex reduction draw random numbers
// from the simplifier's RNG, which OMPL seeds from a process-wide sequence: the same path simplified twice
// comes out different, so a deterministic planner's paths would differ run to run after shortcutting. Seeded
// from the query (not the run), every run of every planner on that query gets the same draws, and simplifyMax
// (no time limit) makes the result independent of machine load as well.

#include <ompl/geometric/PathSimplifier.h>

#include <cstdint>
#include <memory>
#include <string>

namespace ompl_mgs
{
    class SeededPathSimplifier : public ompl::geometric::PathSimplifier
    {
      public:
        SeededPathSimplifier(const ompl::base::SpaceInformationPtr& si, const ompl::base::GoalPtr& goal,
                             std::uint32_t seed);
        /// Restarts the random sequence: the next simplification draws what the first one after construction
        /// with this seed drew.
        void reseed(std::uint32_t seed);
    };

    /// A seed from a name (FNV-1a, 32 bits): the same on every machine and standard library.
    std::uint32_t simplifierSeed(const std::string& name);
}  // namespace ompl_mgs
