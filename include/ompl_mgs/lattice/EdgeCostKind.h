#pragma once
// How a lattice edge is priced: one per primitive (the paper) or by its joint-space length.

#include <string>

namespace ompl_mgs
{
    enum class EdgeCostKind
    {
        Uniform,
        Length
    };

    /// "uniform" or "length" (case-insensitive); anything else throws InputError naming where.
    EdgeCostKind parseEdgeCostKind(const std::string& text, const std::string& where);
    std::string toString(EdgeCostKind kind);
}  // namespace ompl_mgs
