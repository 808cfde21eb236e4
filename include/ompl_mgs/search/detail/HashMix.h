#pragma once
// The one 64-bit mixer of the search core's hash tables (node coordinates, edge keys): the splitmix64
// finaliser, which spreads nearby integers over the whole table. No table is ever iterated, so the mixer
// decides speed only, never a result.

#include <cstdint>

namespace ompl_mgs
{
    namespace detail
    {
        inline std::uint64_t mix64(std::uint64_t x)
        {
            x ^= x >> 30;
            x *= 0xbf58476d1ce4e5b9ULL;
            x ^= x >> 27;
            x *= 0x94d049bb133111ebULL;
            x ^= x >> 31;
            return x;
        }
    }  // namespace detail
}  // namespace ompl_mgs
