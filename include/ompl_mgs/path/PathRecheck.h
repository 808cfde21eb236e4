#pragma once
// Re-checks a returned path more finely than the planner did, to catch motions that clip obstacles between
// the states the planner's motion validator looked at (DESIGN.md 8).

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mgs
{
    /// True when every state of the path is valid and so is every interpolated state of every motion at a
    /// resolution `factor` times finer than the space's (factor * validSegmentCount states per motion).
    /// factor must be at least 1 (std::invalid_argument otherwise).
    bool isPathValidFine(const ompl::base::SpaceInformation& si, const ompl::geometric::PathGeometric& path,
                         unsigned int factor = 4);
}  // namespace ompl_mgs
