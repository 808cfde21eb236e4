#pragma once
// Random numbers that are the same on every standard library: std::mt19937 is fully specified by the standard,
// but std::uniform_real_distribution is not, so doubles are made from the engine's raw 32-bit draws here.
// Used wherever a seeded sequence must reproduce bit for bit (k-means seeding, IK seeds, scenario generators).

#include <cstdint>
#include <random>

namespace ompl_mgs
{
    /// A double in [0, 1) from two 32-bit draws (53 random bits).
    inline double unitFromBits(std::uint32_t high, std::uint32_t low)
    {
        const std::uint64_t bits = (static_cast<std::uint64_t>(high >> 5) << 26) | (low >> 6);
        return static_cast<double>(bits) * (1.0 / 9007199254740992.0);
    }

    /// A double in [0, 1) drawn from engine.
    inline double uniformUnit(std::mt19937& engine)
    {
        const auto high = static_cast<std::uint32_t>(engine());
        const auto low = static_cast<std::uint32_t>(engine());
        return unitFromBits(high, low);
    }
}  // namespace ompl_mgs
