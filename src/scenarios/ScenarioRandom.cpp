#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/scenarios/ScenarioRandom.h>

namespace ompl_mgs
{
    namespace
    {
        std::mt19937 seededEngine(std::uint32_t seed, std::uint32_t stream, std::uint32_t index)
        {
            std::seed_seq sequence{seed, stream, index};
            return std::mt19937(sequence);
        }
    }  // namespace

    ScenarioRandom::ScenarioRandom(std::uint32_t seed, std::uint32_t stream, std::uint32_t index)
        : engine_(seededEngine(seed, stream, index))
    {
    }

    double ScenarioRandom::uniform01()
    {
        return uniformUnit(engine_);  // 27 + 26 bits of two draws, as the reference genrand_res53
    }

    double ScenarioRandom::uniform(double lo, double hi)
    {
        if (!(hi > lo))
            return lo;
        return lo + (hi - lo) * uniform01();
    }

    int ScenarioRandom::integer(int lo, int hi)
    {
        if (hi <= lo)
            return lo;
        const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
        // Largest multiple of span below 2^32: draws above it are rejected so every value is equally likely.
        const std::uint64_t limit = (std::uint64_t{1} << 32) / span * span;
        std::uint64_t draw = static_cast<std::uint32_t>(engine_());
        while (draw >= limit)
            draw = static_cast<std::uint32_t>(engine_());
        return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(draw % span));
    }

    bool ScenarioRandom::chance(double p)
    {
        return uniform01() < p;
    }
}  // namespace ompl_mgs
