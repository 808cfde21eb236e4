#pragma once
// A plan saved by mgs_plan --json, read back for the view: planner, status and the path as states of the
// query's group space. Internal to the view module.

#include <ompl/base/ScopedState.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <map>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct SavedPlan
    {
        std::string planner;
        std::string status;
        bool exact{false};
        std::map<std::string, std::string> counters;  ///< as PlannerData properties ("name TYPE")
        std::vector<ompl::base::ScopedState<>> states;
    };

    /// Reads file; its joint_names must be the group's variables in any order, each path row one value
    /// per name. @throws InputError naming the file and field at fault
    SavedPlan readSavedPlan(const std::string& file, const ProblemContext& context);
}  // namespace ompl_mgs
