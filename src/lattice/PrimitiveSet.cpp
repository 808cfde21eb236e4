#include <ompl_mgs/InputError.h>
#include <ompl_mgs/lattice/PrimitiveSet.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace ompl_mgs
{
    PrimitiveSet::PrimitiveSet(const Lattice& lattice, const std::vector<MotionPrimitive>& primitives,
                               EdgeCostKind kind, const std::string& where)
        : dimension_(lattice.dimension())
    {
        if (primitives.empty())
            throw InputError(where, "no motion primitives");
        costPerLength_ = std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < primitives.size(); ++p)
        {
            const MotionPrimitive& m = primitives[p];
            const std::string name = where + ": primitive " + std::to_string(p);
            if (m.delta.size() != dimension_)
                throw InputError(name, "has " + std::to_string(m.delta.size()) + " steps, the lattice has " +
                                           std::to_string(dimension_) + " dimensions");
            bool moves = false;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                moves = moves || m.delta[i] != 0;
                const LatticeAxis& a = lattice.axis(i);
                // A move of half a turn or more would be interpolated the other way round.
                if (a.angular && 2 * std::abs(m.delta[i]) >= a.period)
                    throw InputError(name, "moves axis " + std::to_string(i) + " by half a turn or more");
            }
            if (!moves)
                throw InputError(name, "does not move");
            const double length = lattice.deltaLength(m.delta.data());
            double cost = m.cost;
            if (cost < 0.0)
                cost = kind == EdgeCostKind::Uniform ? 1.0 : length;
            if (!(cost > 0.0) || !std::isfinite(cost))
                throw InputError(name, "cost must be finite and > 0");
            deltas_.insert(deltas_.end(), m.delta.begin(), m.delta.end());
            costs_.push_back(cost);
            lengths_.push_back(length);
            isShort_.push_back(m.isShort ? 1 : 0);
            hasShort_ = hasShort_ || m.isShort;
            costPerLength_ = std::min(costPerLength_, cost / length);
            longestLength_ = std::max(longestLength_, length);
        }
    }
}  // namespace ompl_mgs
