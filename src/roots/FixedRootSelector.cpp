#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/roots/FixedRootSelector.h>

#include <chrono>

ompl_mgs::FixedRootSelector::FixedRootSelector(std::vector<std::vector<double>> roots, std::string where)
    : roots_(std::move(roots)), where_(std::move(where))
{
}

std::vector<ompl::base::ScopedState<>> ompl_mgs::FixedRootSelector::selectRoots(const RootRequest& request)
{
    const auto begin = std::chrono::steady_clock::now();
    if (!request.si)
        throw InputError(where_, "RootRequest::si is null");
    stats_ = RootSelectionStats{};
    const ompl::base::StateSpacePtr& space = request.si->getStateSpace();
    // The number of reals copyFromReals() reads: the same as copyToReals() writes.
    std::vector<double> probe;
    {
        ompl::base::ScopedState<> any(space);
        space->copyToReals(probe, any.get());
    }
    std::vector<ompl::base::ScopedState<>> result;
    for (std::size_t i = 0; i < roots_.size(); ++i)
    {
        if (roots_[i].size() != probe.size())
            throw InputError(where_ + ": root " + std::to_string(i),
                             "has " + std::to_string(roots_[i].size()) + " values, the space '" +
                                 space->getName() + "' needs " + std::to_string(probe.size()));
        if (result.size() >= request.maxRoots)
            continue;  // keep checking the sizes of the rest
        ompl::base::ScopedState<> root(space);
        space->copyFromReals(root.get(), roots_[i]);
        if (!request.si->satisfiesBounds(root.get()) || !request.si->isValid(root.get()))
        {
            OMPL_WARN("%s: root %zu is invalid (out of bounds or in collision) and is dropped",
                      where_.c_str(), i);
            continue;
        }
        result.push_back(std::move(root));
    }
    stats_.rootsReturned = result.size();
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return result;
}
