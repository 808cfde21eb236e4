#include <ompl_mgs/path/PathRecheck.h>

#include <stdexcept>

namespace ompl_mgs
{
    bool isPathValidFine(const ompl::base::SpaceInformation& si, const ompl::geometric::PathGeometric& path,
                         unsigned int factor)
    {
        if (factor == 0)
            throw std::invalid_argument("isPathValidFine: factor must be at least 1");
        const ompl::base::StateSpace& space = *si.getStateSpace();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (!si.isValid(path.getState(i)))
                return false;
        ompl::base::State* probe = si.allocState();
        bool valid = true;
        for (std::size_t i = 0; valid && i + 1 < path.getStateCount(); ++i)
        {
            const ompl::base::State* from = path.getState(i);
            const ompl::base::State* to = path.getState(i + 1);
            const unsigned int steps = factor * space.validSegmentCount(from, to);
            for (unsigned int k = 1; valid && k < steps; ++k)
            {
                space.interpolate(from, to, static_cast<double>(k) / steps, probe);
                valid = si.isValid(probe);
            }
        }
        si.freeState(probe);
        return valid;
    }
}  // namespace ompl_mgs
