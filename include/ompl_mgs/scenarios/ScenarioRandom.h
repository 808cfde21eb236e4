#pragma once
// The random numbers of the scenario generators: std::mt19937 (fully specified by the standard) seeded
// through std::seed_seq (also specified), with our own mapping to doubles and integers, because the standard
// distributions differ between standard libraries and the generated files must not.

#include <cstdint>
#include <random>

namespace ompl_mgs
{
    class ScenarioRandom
    {
      public:
        /// One independent stream per (seed, stream, index): e.g. (user seed, scenario id, query number).
        ScenarioRandom(std::uint32_t seed, std::uint32_t stream, std::uint32_t index);

        /// Uniform in [0, 1) with 53 random bits.
        double uniform01();
        /// Uniform in [lo, hi) (lo when hi <= lo).
        double uniform(double lo, double hi);
        /// Uniform integer in [lo, hi], both included (lo when hi <= lo); unbiased (rejection).
        int integer(int lo, int hi);
        /// True with probability p.
        bool chance(double p);

      private:
        std::mt19937 engine_;
    };
}  // namespace ompl_mgs
