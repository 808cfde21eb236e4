#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/FocalSearch.h>

#include <cmath>

namespace ompl_mgs
{
    FocalSearch::FocalSearch(const ompl::base::SpaceInformationPtr& si)
        : LatticePlannerBase(si, "FocalSearch")
    {
        setReopen(true);
        declareParam<double>("epsilon", this, &FocalSearch::setEpsilon, &FocalSearch::getEpsilon,
                             "1.:0.1:1000.");
    }

    void FocalSearch::setEpsilon(double epsilon)
    {
        if (!(epsilon >= 1.0) || !std::isfinite(epsilon))
            throw InputError(getName() + ": epsilon",
                             "must be finite and >= 1, got " + std::to_string(epsilon));
        queue_.setEpsilon(epsilon);
        invalidate();
    }

    void FocalSearch::pushOpen(NodeId id)
    {
        queue_.push(id, records_.g(id) + heuristic(id), focalHeuristic(id));
    }
}  // namespace ompl_mgs
