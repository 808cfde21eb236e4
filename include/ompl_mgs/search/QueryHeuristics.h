#pragma once
// The heuristics of one query, built the same way for every lattice planner (WAStar, FocalSearch, MGS):
//  - h orders OPEN (f = g + h). Parameter heuristic: "joint" (default: joint-space distance to the nearest
//    exact goal, or GoalRegion::distanceGoal without goal states; admissible and consistent), "task"
//    (end-effector distance, needs a TaskSpaceProvider) or "user" (a function of the state).
//  - h-hat orders FOCAL (focal_heuristic, search/FocalHeuristic.h); with heuristic "task" it is h itself.
// Both are cached per node, so each costs one virtual call per node of the query.

#include <ompl/base/goals/GoalRegion.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/Heuristic.h>
#include <ompl_mgs/search/LatticeGraph.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct HeuristicChoice
    {
        std::string admissible = "joint";  ///< "joint", "task" or "user"
        std::function<double(const ompl::base::State*)> user;
        std::string focal = "task";  ///< a focal_heuristic name
        std::shared_ptr<const TaskSpaceProvider> taskSpace;
    };

    class QueryHeuristics
    {
      public:
        /// graph: reset with the query's start and goals. region: the goal (its distanceGoal is h when there
        /// are no goal nodes). exactGoals: the goal nodes are the goal itself (GoalState(s)), not samples of
        /// a region. Throws InputError when the choice cannot be made (e.g. "user" without a function).
        QueryHeuristics(const LatticeGraph& graph, const HeuristicChoice& choice,
                        const ompl::base::GoalRegion* region, bool exactGoals);

        double h(NodeId id) { return cached(hCache_, *admissible_, id); }
        double hFocal(NodeId id) { return focal_ ? cached(focalCache_, *focal_, id) : h(id); }
        const Heuristic& admissible() const { return *admissible_; }

      private:
        double cached(std::vector<double>& cache, const Heuristic& heuristic, NodeId id);

        const LatticeGraph& graph_;
        std::unique_ptr<Heuristic> admissible_;
        std::unique_ptr<Heuristic> focal_;  // null: FOCAL orders by h
        std::vector<double> hCache_;
        std::vector<double> focalCache_;
    };
}  // namespace ompl_mgs
