#pragma once
// The heuristics of one query, built the same way for every lattice planner (WAStar, FocalSearch, MGS):
//  - h orders OPEN (f = g + h). Parameter heuristic: "joint" (default: joint-space distance to the nearest
//    exact goal, or GoalRegion::distanceGoal without goal states; admissible and consistent), "task"
//    (end-effector distance, needs a TaskSpaceProvider), "bfs" (the workspace BFS distance in cells, one long
//    primitive's cost per cell as the paper's baselines price it; needs a WorkspaceDistance) or "user" (a
//    function of the state). Only "joint" is admissible: the others give up the planners' cost bound.
//  - h-hat orders FOCAL (focal_heuristic, search/FocalHeuristic.h; a list gives one order per name); with
//    heuristic "task" it is h itself.
//  - extra inadmissible heuristics by name, in cost units (MHA*'s queues): "bfs" (as heuristic "bfs") and
//    "task" (the end-effector distance in the same cells: metres / cell size x one long primitive's cost).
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
    /// Metres per cell of the extra "task" heuristic when no workspace distance gives a cell size.
    constexpr double DEFAULT_TASK_CELL = 0.05;

    /// The names HeuristicChoice::extra accepts (MHA*'s queues), comma-joined for messages.
    const std::string& validExtraHeuristics();
    /// Throws InputError(where, "unknown heuristic '...' (valid: ...)") unless name is one of them.
    void checkExtraHeuristicName(const std::string& name, const std::string& where);

    struct HeuristicChoice
    {
        std::string admissible = "joint";  ///< "joint", "task" or "user"
        std::function<double(const ompl::base::State*)> user;
        std::string focal = "task";  ///< a focal_heuristic name
        std::shared_ptr<const TaskSpaceProvider> taskSpace;
        /// For "bfs" and the bfs focal orders; prepared here for the query's goal when one of them is chosen.
        std::shared_ptr<WorkspaceDistance> workspace;
        /// A mobile base's floor distance and where its x and y are (FOCAL's joint terms), prepared here for
        /// the first goal's base position.
        std::shared_ptr<PlanarBaseDistance> base;
        /// The floor distance that keeps the base's turning circle off obstacles ("joint_clear"; may be
        /// null).
        std::shared_ptr<PlanarBaseDistance> baseClear;
        PlanarBaseDims baseDims;
        /// The planner also searches from the goal states (MGS with goal roots): the goal's search then
        /// supplies the arm's posture at the goal, which an order on the hand's position alone does not see
        /// ("auto").
        bool goalSearch = false;
        /// Extra inadmissible heuristics ("bfs", "task"), e.g. MHA*'s queues.
        std::vector<std::string> extra;
        /// Asked while the workspace distance is prepared (the planner's termination condition; may be
        /// empty); used during construction only.
        std::function<bool()> stop;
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
        /// FOCAL's first order (focal_heuristic's first name).
        double hFocal(NodeId id) { return hFocal(0, id); }
        /// FOCAL's order k < focalCount().
        double hFocal(std::size_t k, NodeId id)
        {
            return focals_[k] ? cached(focalCaches_[k], *focals_[k], id) : h(id);
        }
        std::size_t focalCount() const { return focals_.size(); }
        /// The focal_heuristic names FOCAL is ordered by for this query, after "auto" and the folds (empty
        /// when the admissible heuristic is "task", which orders FOCAL itself).
        const std::vector<std::string>& focalNames() const { return focalNames_; }
        /// Writes the focalCount() focal keys of id.
        void focalKeys(NodeId id, double* keys)
        {
            for (std::size_t k = 0; k < focals_.size(); ++k)
                keys[k] = hFocal(k, id);
        }
        /// The i-th extra heuristic of the choice (HeuristicChoice::extra).
        double hExtra(std::size_t i, NodeId id) { return cached(extraCaches_[i], *extra_[i], id); }
        std::size_t extraCount() const { return extra_.size(); }
        const Heuristic& admissible() const { return *admissible_; }
        /// The workspace distance prepared for this query (null when no choice needed it).
        const std::shared_ptr<WorkspaceDistance>& workspace() const { return workspace_; }
        /// Seconds spent preparing it.
        double workspaceSeconds() const { return workspaceSeconds_; }
        /// HeuristicChoice::stop ended the preparation: these heuristics are not to be searched with.
        bool stopped() const { return stopped_; }

      private:
        double cached(std::vector<double>& cache, const Heuristic& heuristic, NodeId id);

        const LatticeGraph& graph_;
        std::unique_ptr<Heuristic> admissible_;
        std::vector<std::unique_ptr<Heuristic>> focals_;  // one per order; null: that order is h
        std::vector<std::string> focalNames_;
        std::vector<std::unique_ptr<Heuristic>> extra_;
        std::vector<std::vector<double>> extraCaches_;
        std::shared_ptr<WorkspaceDistance> workspace_;
        double workspaceSeconds_ = 0.0;
        bool stopped_ = false;
        std::vector<double> hCache_;
        std::vector<std::vector<double>> focalCaches_;
    };
}  // namespace ompl_mgs
