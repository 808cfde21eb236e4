#include <ompl_mgs/roots/NoRootSelector.h>

std::vector<ompl::base::ScopedState<>> ompl_mgs::NoRootSelector::selectRoots(const RootRequest& /*request*/)
{
    stats_ = RootSelectionStats{};
    return {};
}
