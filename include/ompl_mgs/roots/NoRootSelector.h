#pragma once
// No intermediate roots: MGS then runs the anchor search alone (plus goal roots if another selector adds
// them).

#include <ompl_mgs/roots/RootSelector.h>

namespace ompl_mgs
{
    class NoRootSelector : public RootSelector
    {
      public:
        std::string name() const override { return "none"; }
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;
    };
}  // namespace ompl_mgs
