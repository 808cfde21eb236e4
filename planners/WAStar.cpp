#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/WAStar.h>

#include <cmath>

namespace ompl_mgs
{
    WAStar::WAStar(const ompl::base::SpaceInformationPtr& si) : LatticePlannerBase(si, "WAStar")
    {
        declareParam<double>("weight", this, &WAStar::setWeight, &WAStar::getWeight, "1.:0.1:1000.");
    }

    void WAStar::setWeight(double weight)
    {
        if (!(weight >= 1.0) || !std::isfinite(weight))
            throw InputError(getName() + ": weight",
                             "must be finite and >= 1, got " + std::to_string(weight));
        weight_ = weight;
        invalidate();
    }

    void WAStar::pushOpen(NodeId id)
    {
        open_.push(id, records_.g(id) + weight_ * heuristic(id));
    }
}  // namespace ompl_mgs
