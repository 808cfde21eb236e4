#pragma once
// Multi-Graph Search (I. Mishani and M. Likhachev, "Multi Graph Search for High-Dimensional Robot Motion
// Planning") as an OMPL planner: an anchor focal search from the start and connect searches from roots
// (goal states, user roots or a RootSelector), merged as they meet. Bounded suboptimal (epsilon) and
// complete on the lattice, deterministic. The search itself is ompl_mgs::MgsSearch (src/mgs); this class
// handles the OMPL contract (problem, parameters, statuses, planner data). Parameters: docs/mgs.md.

#include <ompl_mgs/mgs/MgsSettings.h>
#include <ompl_mgs/planners/LatticePlannerBase.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class MgsSearch;
    class RootSelector;
    using RootSelectorPtr = std::shared_ptr<RootSelector>;

    class MGS : public LatticePlannerBase
    {
      public:
        explicit MGS(const ompl::base::SpaceInformationPtr& si);
        ~MGS() override;

        void clear() override;
        using ompl::base::Planner::solve;  // solve(seconds) and friends
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /// Suboptimality bound of the anchor's focal search (>= 1, default 50).
        void setEpsilon(double epsilon);
        double getEpsilon() const { return settings_.epsilon; }
        /// m: sub-graphs including the anchor (1..64, default 10).
        void setMaxSubgraphs(unsigned int m);
        unsigned int getMaxSubgraphs() const { return settings_.maxSubgraphs; }
        /// TryToConnect's radius in lengths of the longest primitive (default 8; < 0: none, the paper's
        /// rule).
        void setConnectRadius(double radius);
        double getConnectRadius() const { return connectRadius_; }
        static constexpr double DEFAULT_CONNECT_RADIUS = 8.0;
        /// Re-evaluate stale h_connect keys when a connect search pops (default on).
        void setRefreshKeys(bool refresh) { settings_.refreshConnectKeys = refresh; }
        bool getRefreshKeys() const { return settings_.refreshConnectKeys; }
        /// With lazy_edges, connect searches lazy too (default on; off = the anchor only).
        void setLazyConnect(bool lazy) { settings_.lazyConnect = lazy; }
        bool getLazyConnect() const { return settings_.lazyConnect; }
        /// Lazy h_connect keys: lower bounds from the parent, the true key when popped (MgsSettings).
        void setLazyConnectKeys(bool lazy) { settings_.lazyConnectKeys = lazy; }
        bool getLazyConnectKeys() const { return settings_.lazyConnectKeys; }
        /// h_connect keys within (1 + a) of the nearest frontier distance (a cheaper query; 0 = exact).
        void setKeyApproximation(double a);
        double getKeyApproximation() const { return settings_.keyApproximation; }
        /// TryToConnect's frontier state within (1 + a) of the nearest one (a cheaper query; 0 = exact).
        void setConnectApproximation(double a);
        double getConnectApproximation() const { return settings_.connectApproximation; }
        /// Key re-evaluations per connect pop (default 8).
        void setKeyRefreshBudget(unsigned int budget) { settings_.keyRefreshBudget = budget; }
        unsigned int getKeyRefreshBudget() const { return settings_.keyRefreshBudget; }

        /// Roots: "goal" (default), "none", "fixed", or the name of an installed selector ("retreat",
        /// "workspace"; configurePlannerForRobot installs both and selects "retreat").
        void setRootSelection(const std::string& name);
        const std::string& getRootSelection() const { return rootSelection_; }
        /// FOCAL's order: "auto" (default: with a mobile base "joint,joint_clear,bfs,bfs_joint" in turn, for
        /// an arm with a workspace distance "bfs" (with a goal root) or "bfs_joint", without a task space
        /// "joint"), "joint", "joint_clear", "task_joint", "task"
        /// (the paper's), "bfs", "bfs_joint", or a list taken in turn (search/FocalHeuristic.h; docs/mgs.md
        /// has the measurements behind the default).
        void setFocalHeuristic(const std::string& name);
        const std::string& getFocalHeuristic() const { return focalHeuristicName_; }
        /// Installs a selector (e.g. workspace attractors), replacing one of the same name, and selects it.
        void setRootSelector(RootSelectorPtr selector);
        /// Installs a selector without selecting it (root_selection=NAME selects it later).
        void addRootSelector(RootSelectorPtr selector);
        /// The installed selector that root_selection names (null for goal, none and fixed).
        RootSelectorPtr getRootSelector() const { return rootSelector(rootSelection_); }
        /// The installed selector of that name, or null.
        RootSelectorPtr rootSelector(const std::string& name) const;
        /// User roots as "q1;q2" with comma-separated values (copyFromReals order); selects "fixed".
        void setRoots(const std::string& roots);
        const std::string& getRoots() const { return rootsText_; }
        /// The same as setRoots, from values.
        void setFixedRoots(std::vector<std::vector<double>> roots);
        const std::vector<std::vector<double>>& getFixedRoots() const { return fixedRoots_; }

        /// Record every expansion with its sub-graph (MgsSearch::expansionLog()).
        void setLogExpansions(bool log) { settings_.logExpansions = log; }

        /// The current search (null before the first solve() or after clear()).
        const MgsSearch* search() const { return search_.get(); }
        double rootSelectionTime() const { return rootSelectionTime_; }
        std::size_t rootsSelected() const { return rootsSelected_; }

      private:
        bool startQuery(const ompl::base::PlannerTerminationCondition& ptc,
                        ompl::base::PlannerStatus& status);
        void publish();
        std::vector<ompl::base::ScopedState<>> selectRoots(
            const ompl::base::State* start, const std::vector<const ompl::base::State*>& goals,
            const ompl::base::PlannerTerminationCondition& ptc);

        MgsSettings settings_;
        double connectRadius_{DEFAULT_CONNECT_RADIUS};
        std::string rootSelection_{"goal"};
        std::string focalHeuristicName_{"auto"};
        std::vector<RootSelectorPtr> selectors_;  ///< installed ones, in installation order
        std::string rootsText_;
        std::vector<std::vector<double>> fixedRoots_;

        std::unique_ptr<MgsSearch> search_;
        std::atomic<std::uint64_t> expansions_{0};  // read by the progress property from another thread
        double rootSelectionTime_{0.0};
        std::size_t rootsSelected_{0};
        bool published_{false};
    };
}  // namespace ompl_mgs
