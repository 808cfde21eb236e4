#pragma once
// Node identifiers: indices into the NodeTable shared by every search over one lattice.

#include <cstdint>
#include <limits>

namespace ompl_mgs
{
    using NodeId = std::uint32_t;
    constexpr NodeId INVALID_NODE = std::numeric_limits<NodeId>::max();
}  // namespace ompl_mgs
