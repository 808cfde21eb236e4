#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/EdgeCostKind.h>

#include <algorithm>
#include <cctype>

namespace ompl_mgs
{
    EdgeCostKind parseEdgeCostKind(const std::string& text, const std::string& where)
    {
        std::string lower = text;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower == "uniform")
            return EdgeCostKind::Uniform;
        if (lower == "length")
            return EdgeCostKind::Length;
        throw InputError(where, "unknown edge cost kind '" + text + "' (valid: uniform, length)");
    }

    std::string toString(EdgeCostKind kind)
    {
        return kind == EdgeCostKind::Uniform ? "uniform" : "length";
    }
}  // namespace ompl_mgs
