#pragma once
// Planner names -> ompl::base::PlannerAllocator, shared by the programs and the benchmarks.
// withDefaults() holds MGS, WAStar, FocalSearch and OMPL's RRTConnect, BiTRRT, PRM, RRT, BiEST and RRTstar;
// add() registers more. Lookup is case-insensitive; names are
// listed in registration order.

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_mgs
{
    class PlannerRegistry
    {
      public:
        /// An empty registry.
        PlannerRegistry() = default;
        /// Our lattice planners and OMPL's common ones.
        static PlannerRegistry withDefaults();

        /// Registers (or replaces, matching case-insensitively) a planner under name.
        void add(const std::string& name, ompl::base::PlannerAllocator allocator);
        bool contains(const std::string& name) const;
        /// Names as registered, in registration order.
        std::vector<std::string> names() const;
        /// The allocator of name; unknown names throw InputError listing the known ones.
        const ompl::base::PlannerAllocator& allocator(const std::string& name) const;
        /// allocator(name)(si).
        ompl::base::PlannerPtr create(const std::string& name,
                                      const ompl::base::SpaceInformationPtr& si) const;

      private:
        struct Entry
        {
            std::string name;
            std::string key;  // lower case
            ompl::base::PlannerAllocator allocator;
        };
        const Entry* find(const std::string& name) const;
        std::vector<Entry> entries_;
    };

    /// Applies "KEY=VALUE" settings through planner->params(). An unknown key throws InputError naming it
    /// and the valid keys; a value the parameter rejects throws InputError naming key and value.
    /// where prefixes the messages (e.g. "mgs_plan: --param").
    void applyPlannerParams(ompl::base::Planner& planner, const std::vector<std::string>& settings,
                            const std::string& where = "planner parameters");
}  // namespace ompl_mgs
