#pragma once
// The common base of the lattice planners (WAStar, FocalSearch, MGS): the lattice and search parameters,
// setup() (the lattice is built and the space checked here), and the translation between an OMPL problem and
// a search: start and goals into the query's LatticeGraph, the query's heuristics, the solution path out.
// The searches themselves live in src/search (BestFirstSearch) and src/mgs (MgsSearch).
// Parameters and statuses: docs/search_core.md.

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl_mgs/lattice/EdgeCostKind.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/NodeId.h>
#include <ompl_mgs/search/PlanarBaseDistance.h>
#include <ompl_mgs/search/SearchOutcome.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class LatticeGraph;
    class QueryHeuristics;
    class WorkspaceDistance;

    class LatticePlannerBase : public ompl::base::Planner
    {
      public:
        LatticePlannerBase(const ompl::base::SpaceInformationPtr& si, const std::string& name);
        ~LatticePlannerBase() override;

        /// Builds the lattice; throws InputError when the space cannot be represented or a parameter is bad.
        void setup() override;
        /// Frees every node and search record; the planner stays set up.
        void clear() override;

        /// Lattice step: "" = 1 degree (SO2) / 1 cm (RealVector) per axis, one value for all, or "r1,r2,...".
        void setResolution(const std::string& resolution);
        const std::string& getResolution() const { return resolution_; }
        /// Long single-joint primitives, in lattice steps.
        void setLongSteps(int steps);
        int getLongSteps() const { return longSteps_; }
        /// Short single-joint primitives near the start and goals, in lattice steps (0 = none).
        void setShortSteps(int steps);
        int getShortSteps() const { return shortSteps_; }
        /// Where short primitives apply (< 0: automatic).
        void setAdaptiveThreshold(double threshold);
        double getAdaptiveThreshold() const { return adaptiveThreshold_; }
        /// Edge cost: "uniform" (1 per primitive, the paper) or "length" (joint-space length).
        void setEdgeCost(const std::string& kind);
        std::string getEdgeCost() const { return toString(edgeCost_); }
        /// Node cap: reaching it stops the search (ABORT).
        void setMaxNodes(unsigned int maxNodes);
        unsigned int getMaxNodes() const { return maxNodes_; }
        /// Expansion budget (0 = none): the same answer on any machine.
        void setMaxExpansions(unsigned int maxExpansions);
        unsigned int getMaxExpansions() const { return maxExpansions_; }
        /// Joint-space distance from which the straight motion to an exact goal is tried (< 0: automatic).
        void setGoalThreshold(double threshold);
        double getGoalThreshold() const { return goalThreshold_; }
        /// Also try the straight motion to a goal from states whose end effector is this close to the goal's
        /// (metres; 0 = off; needs a TaskSpaceProvider).
        void setSnapDistance(double metres);
        double getSnapDistance() const { return snapDistance_; }
        /// OPEN's heuristic: "joint", "task", "bfs" or "user".
        void setHeuristicName(const std::string& name);
        const std::string& getHeuristicName() const { return heuristicName_; }
        /// Re-open closed states whose g improves.
        void setReopen(bool reopen);
        bool getReopen() const { return reopen_; }
        /// Check edges when their target is popped, not when generated.
        void setLazyEdges(bool lazy);
        bool getLazyEdges() const { return lazyEdges_; }
        /// Check a new node's state with the first motion into it, not when it is generated.
        void setLazyStates(bool lazy);
        bool getLazyStates() const { return lazyStates_; }

        /// Replaces the single-joint primitives by a user set (e.g. the 8-connected moves of a grid); an
        /// empty set restores the single-joint ones.
        void setPrimitives(std::vector<MotionPrimitive> primitives);
        /// End-effector positions: enables heuristic "task" and a task-space adaptive threshold (metres).
        void setTaskSpaceProvider(std::shared_ptr<const TaskSpaceProvider> provider);
        /// The workspace BFS distance of the end effector (heuristic "bfs", focal_heuristic "bfs" and
        /// "bfs_joint"); prepared for each query's goal inside solve().
        void setWorkspaceDistance(std::shared_ptr<WorkspaceDistance> distance);
        const std::shared_ptr<WorkspaceDistance>& getWorkspaceDistance() const { return workspace_; }
        /// A mobile base: its floor distance and where its x and y are among the state's values; FOCAL's
        /// joint terms then route the base around obstacles. clearDistance (optional): the floor distance
        /// that keeps the base's turning circle off obstacles, for focal_heuristic "joint_clear".
        void setPlanarBase(std::shared_ptr<PlanarBaseDistance> distance, PlanarBaseDims dims,
                           std::shared_ptr<PlanarBaseDistance> clearDistance = nullptr);
        /// A user heuristic (cost-to-go in edge-cost units); selects heuristic "user".
        void setHeuristic(std::function<double(const ompl::base::State*)> heuristic);

        /// The query's graph (null before setup()).
        const LatticeGraph* graph() const { return graph_.get(); }
        /// The graph's counters: valid lattice nodes generated, state checks, motion checks.
        std::uint64_t generated() const;
        std::uint64_t stateChecks() const;
        std::uint64_t motionChecks() const;

      protected:
        /// value, checked as a bound or weight: finite and >= 1, else InputError("<planner>: <parameter>").
        double checkedWeight(double value, const std::string& parameter) const;
        /// Builds the graph for the current parameters (setup(), and solve() after a parameter changed).
        void configure();
        /// Marks the search to be restarted at the next solve() (a parameter changed).
        void invalidate() { configured_ = false; }
        /// True while a search for the current problem definition is under way (or solved).
        bool queryStarted() const { return queryStarted_ && configured_ && queryProblem_ == pdef_; }
        void endQuery() { queryStarted_ = false; }
        /// Starts a query: rebuilds the graph if needed, puts the start and goals in it and makes the
        /// heuristics (FOCAL ordered by focalHeuristic; extraHeuristics for planners with more queues;
        /// goalSearch: HeuristicChoice::goalSearch). False with status set when the problem is unusable.
        bool beginQuery(const ompl::base::PlannerTerminationCondition& ptc, const std::string& focalHeuristic,
                        ompl::base::PlannerStatus& status,
                        const std::vector<std::string>& extraHeuristics = {}, bool goalSearch = false);
        LatticeGraph& mutableGraph() { return *graph_; }
        QueryHeuristics& heuristics() { return *heuristics_; }
        /// The goal region a search also ends in (any satisfying state), or null when only the exact goal
        /// states end it (GoalState, GoalStates).
        const ompl::base::GoalRegion* searchGoalRegion() const
        {
            return exactGoalsOnly_ ? nullptr : goalRegion_;
        }
        bool exactGoalsOnly() const { return exactGoalsOnly_; }
        /// Adds the path through these nodes to the problem definition.
        void publishPath(const std::vector<NodeId>& path);
        /// The planner status of a search outcome other than Solved, with the message users need.
        ompl::base::PlannerStatus unsolvedStatus(SearchOutcome outcome, std::uint64_t expansions) const;
        /// The graph's counters as planner-data properties (nodes, state and motion checks).
        void addGraphProperties(ompl::base::PlannerData& data) const;

      private:
        std::string resolution_;
        int longSteps_ = 7;
        int shortSteps_ = 4;
        double adaptiveThreshold_ = -1.0;
        EdgeCostKind edgeCost_ = EdgeCostKind::Length;
        unsigned int maxNodes_ = 2000000;
        unsigned int maxExpansions_ = 0;
        double goalThreshold_ = -1.0;
        double snapDistance_ = 0.0;
        std::string heuristicName_ = "joint";
        bool reopen_ = false;
        bool lazyEdges_ = true;
        bool lazyStates_ = true;
        std::vector<MotionPrimitive> userPrimitives_;
        std::shared_ptr<const TaskSpaceProvider> taskSpace_;
        std::shared_ptr<WorkspaceDistance> workspace_;
        std::shared_ptr<PlanarBaseDistance> base_;
        std::shared_ptr<PlanarBaseDistance> baseClear_;
        PlanarBaseDims baseDims_;
        std::function<double(const ompl::base::State*)> userHeuristic_;

        std::unique_ptr<LatticeGraph> graph_;
        std::unique_ptr<QueryHeuristics> heuristics_;
        bool configured_ = false;
        bool queryStarted_ = false;
        // The problem the current query belongs to: a new problem definition restarts the search.
        ompl::base::ProblemDefinitionPtr queryProblem_;
        const ompl::base::GoalRegion* goalRegion_ = nullptr;
        bool exactGoalsOnly_ = true;
    };
}  // namespace ompl_mgs
