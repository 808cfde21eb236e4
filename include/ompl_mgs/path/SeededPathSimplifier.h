#pragma once
// OMPL's PathSimplifier made deterministic, for shortcutting benchmark and mgs_plan paths.
// - The seed: shortcutting and vertex reduction draw random numbers from the simplifier's RNG, which OMPL
// seeds
//   from a process-wide sequence, so the same path simplified twice comes out different. Seeded from the
//   query (not the run), every run of every planner on that query gets the same draws.
// - The repair: OMPL's simplifyMax ends its smoothing and its vertex reduction with
//   PathGeometric::checkAndRepair, which resamples any state left in collision with a
//   UniformValidStateSampler seeded from that same process-wide sequence (it happens when B-spline smoothing
//   subdivides a segment whose midpoint the motion checks skipped). simplifyDeterministically() runs the same
//   steps in the same order with the same draws, but undoes a step that leaves the path invalid instead of
//   resampling. Where no step leaves the path invalid (it also checks after the shortcuts, where OMPL does
//   not) its result is simplifyMax's, bit for bit.
// No time limit either way: the result does not depend on machine load.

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

        /// simplifyMax's rounds until vertex reduction stops helping: shortcuts (and better goals when the
        /// goal can be sampled), B-spline smoothing, vertex reduction and collapsing. A step whose result
        /// fails path.check() is undone. Returns path.check() of the result.
        bool simplifyDeterministically(ompl::geometric::PathGeometric& path);

      private:
        /// OMPL's random shortcutting step, under its name in the OMPL version we build against.
        bool shortcut(ompl::geometric::PathGeometric& path);

        /// Runs `step` on `path`; restores the path as it was if the step left it invalid. Returns whether
        /// the step was kept.
        template <typename Step>
        bool keepIfValid(ompl::geometric::PathGeometric& path, const Step& step);
    };

    /// A seed from a name (FNV-1a, 32 bits): the same on every machine and standard library.
    std::uint32_t simplifierSeed(const std::string& name);
}  // namespace ompl_mgs
