#pragma once
// User-given roots (e.g. from a configuration file). Each root is a vector of reals in the order of the
// space's copyFromReals(); a root with the wrong number of values throws InputError, an invalid or
// out-of-bounds root is dropped with OMPL_WARN. Roots are handed out in the order given, up to the budget.

#include <ompl_mgs/roots/RootSelector.h>

namespace ompl_mgs
{
    class FixedRootSelector : public RootSelector
    {
      public:
        /// @param where names the source of the roots in error messages (file and field)
        explicit FixedRootSelector(std::vector<std::vector<double>> roots, std::string where = "fixed roots");
        std::string name() const override { return "fixed"; }
        std::vector<ompl::base::ScopedState<>> selectRoots(const RootRequest& request) override;
        const std::vector<std::vector<double>>& roots() const { return roots_; }

      private:
        std::vector<std::vector<double>> roots_;
        std::string where_;
    };
}  // namespace ompl_mgs
