#pragma once
// Plan views of benchmark runs (mgs_benchmark --view QUERY): the page of each planner's first run on a chosen
// query, written from that run itself (its path after the shortcutting, its PlannerData), not from a run of
// its own.

#include <ompl_mgs/benchmark/ExperimentRunner.h>
#include <ompl_mgs/scene/ProblemContext.h>

#include <memory>
#include <string>

namespace ompl_mgs
{
    /// An ExperimentSpec::afterRun hook writing folder/LABEL.html for the first run of each planner (LABEL:
    /// its name in the benchmark). endEffectorLink as PlanViewOptions. Creates folder.
    /// @throws InputError when folder cannot be created
    std::function<void(const ompl::base::Planner&, const ompl::base::ProblemDefinition&)> planViewWriter(
        std::shared_ptr<const ProblemContext> context, const std::string& folder,
        const std::string& endEffectorLink);
}  // namespace ompl_mgs
