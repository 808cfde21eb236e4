#pragma once
// Multi-Graph Search (I. Mishani and M. Likhachev, "Multi Graph Search for High-Dimensional Robot Motion
// Planning") as an OMPL planner: an anchor focal search from the start and connect searches from roots
// (goal states, user roots or a RootSelector), merged as they meet. Bounded suboptimal (epsilon) and
// complete on the lattice, deterministic. The search itself is ompl_mgs::MgsSearch; this class handles
// the OMPL contract (start/goal, parameters, statuses, planner data) on top of LatticePlannerBase.
//
// Parameters (besides those of LatticePlannerBase): epsilon (>= 1, default 50), max_subgraphs (m, anchor
// included, 1..64, default 10), connect_radius (in lengths of the longest primitive, so that one value
// fits grids and arms alike; < 0 = infinite, the paper's rule; default DEFAULT_CONNECT_RADIUS),
// root_selection ("goal" | "none" | "fixed" | "workspace" once a workspace selector is installed), roots
// ("q1;q2;..." with comma-separated values, used by "fixed" after the goal roots), refresh_keys and
// key_refresh_budget (lazy h_connect re-evaluation). reopen defaults to on (the epsilon bound needs it).
// lazy_edges (from the base, default on): successor motions are checked when a successor is popped, in the
// anchor and (lazy_connect, default on) in the connect searches; TryToConnect, goal and off-lattice edges
// stay eager (docs/mgs.md, "Lazy edges").

#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/roots/RootSelector.h>
#include <ompl_mgs/mgs/MgsSearch.h>

#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class MGS : public LatticePlannerBase
    {
      public:
        explicit MGS(const ompl::base::SpaceInformationPtr& si);
        ~MGS() override;

        void clear() override;
        using ompl::base::Planner::solve;  // solve(seconds) and friends
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        void getPlannerData(ompl::base::PlannerData& data) const override;

        void setEpsilon(double epsilon);
        double getEpsilon() const { return settings_.epsilon; }
        void setMaxSubgraphs(unsigned int m);
        unsigned int getMaxSubgraphs() const { return settings_.maxSubgraphs; }
        /// Measured on the Figure 1 grid and random 3D grids (docs/mgs.md): far connections cost long failing
        /// motion checks and give long straight detours.
        static constexpr double DEFAULT_CONNECT_RADIUS = 8.0;

        /// In lengths of the longest primitive; < 0: no radius (the paper).
        void setConnectRadius(double radius);
        double getConnectRadius() const { return connectRadius_; }
        void setRefreshKeys(bool refresh) { settings_.refreshConnectKeys = refresh; }
        bool getRefreshKeys() const { return settings_.refreshConnectKeys; }
        /// With lazy_edges, connect searches lazy too (default on; off = the anchor only, see docs/mgs.md).
        void setLazyConnect(bool lazy) { settings_.lazyConnect = lazy; }
        bool getLazyConnect() const { return settings_.lazyConnect; }
        void setKeyRefreshBudget(unsigned int budget) { settings_.keyRefreshBudget = budget; }
        unsigned int getKeyRefreshBudget() const { return settings_.keyRefreshBudget; }

        /// "goal", "none", "fixed", or the name of the installed selector ("workspace").
        void setRootSelection(const std::string& name);
        const std::string& getRootSelection() const { return rootSelection_; }
        /// FOCAL's order (search/FocalHeuristic.h): "task_joint" (default), "task" (the paper's end-effector
        /// distance) or "joint". Unused with heuristic "task", where the task-space heuristic is the admissible
        /// one and orders FOCAL too.
        void setFocalHeuristic(const std::string& name);
        const std::string& getFocalHeuristic() const { return focalHeuristicName_; }
        /// Installs a selector (e.g. workspace attractors) and selects it.
        void setRootSelector(RootSelectorPtr selector);
        const RootSelectorPtr& getRootSelector() const { return customSelector_; }
        /// User roots as "q1;q2" with comma-separated values (copyFromReals order); selects "fixed".
        void setRoots(const std::string& roots);
        const std::string& getRoots() const { return rootsText_; }
        /// The same as setRoots, from values.
        void setFixedRoots(std::vector<std::vector<double>> roots);
        const std::vector<std::vector<double>>& getFixedRoots() const { return fixedRoots_; }

        /// Record every expansion with its sub-graph (see MgsSearch::expansionLog()).
        void setLogExpansions(bool log) { settings_.logExpansions = log; }

        /// The current search (null before the first solve() or after clear()).
        const MgsSearch* search() const { return search_.get(); }
        double rootSelectionTime() const { return rootSelectionTime_; }
        std::size_t rootsSelected() const { return rootsSelected_; }

      protected:
        // MGS keeps its queues in MgsSearch; the base's single-queue hooks only see the start pushed by
        // beginSearch(), which MGS re-inserts into its own anchor.
        void pushOpen(NodeId) override {}
        bool openEmpty() const override { return search_ == nullptr; }
        NodeId popBest() override { return INVALID_NODE; }
        void clearOpen() override {}

      private:
        bool startMgs(ompl::base::PlannerStatus& status);
        void publish();
        std::vector<ompl::base::ScopedState<>> selectRoots(
            const ompl::base::State* start, const std::vector<const ompl::base::State*>& goals);

        MgsSettings settings_;
        double connectRadius_{DEFAULT_CONNECT_RADIUS};
        std::string rootSelection_{"goal"};
        std::string focalHeuristicName_{"task_joint"};
        RootSelectorPtr customSelector_;
        std::string rootsText_;
        std::vector<std::vector<double>> fixedRoots_;

        std::unique_ptr<AdaptivePrimitiveRule> rule_;
        std::unique_ptr<Heuristic> admissible_;
        std::unique_ptr<Heuristic> focal_;
        std::unique_ptr<MgsSearch> search_;
        double rootSelectionTime_{0.0};
        std::size_t rootsSelected_{0};
        bool published_{false};
    };
}  // namespace ompl_mgs
