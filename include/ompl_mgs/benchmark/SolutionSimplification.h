#pragma once
// What ompl::tools::Benchmark does with Request::simplify set, done in the post-run event instead so that it
// is deterministic: the solution path the problem definition holds is simplified in place with
// SeededPathSimplifier::simplifyDeterministically (Benchmark would call SimpleSetup::simplifySolution, whose
// repair step resamples from a process-seeded sampler), and OMPL's seven columns are written with OMPL's names
// and meaning, so that ompl_benchmark_statistics, Planner Arena and our reports read them as before:
//   simplification time REAL                    seconds spent simplifying
//   simplified solution length REAL             PathGeometric::length
//   simplified solution smoothness REAL         PathGeometric::smoothness
//   simplified solution clearance REAL          PathGeometric::clearance
//   simplified solution segments INTEGER        states - 1
//   simplified correct solution BOOLEAN         PathGeometric::check
//   simplified correct solution strict BOOLEAN  check with the space's valid segment count factor x4
// Runs without a solution path get none of them, as with OMPL.

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_mgs/path/SeededPathSimplifier.h>

namespace ompl_mgs
{
    void simplifySolutionOfRun(ompl::geometric::SimpleSetup& setup, SeededPathSimplifier& simplifier,
                               ompl::tools::Benchmark::RunProperties& run);
}  // namespace ompl_mgs
