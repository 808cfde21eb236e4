#pragma once
// The common base of our lattice planners (WAStar, FocalSearch, MGS): lattice and primitive parameters,
// setup (the lattice is built and the space checked here), start and goal handling, the single-search loop,
// path extraction and planner data. Derived planners supply the queue (pushOpen / popBest) or, like MGS,
// their own solve() on top of graph() with their own SearchRecords.
//
// Parameters (declareParam, settable as strings): resolution ("" = 1 degree / 1 cm per axis, one value for
// every axis, or "r1,r2,..."), long_steps and short_steps (primitive sizes in lattice steps; short 0 = none),
// adaptive_threshold (joint-space distance, metres with a TaskSpaceProvider), edge_cost ("uniform" |
// "length"), max_nodes, goal_threshold (joint-space distance from which the straight motion to an exact goal
// is tried; < 0 = twice the longest primitive), heuristic ("joint" | "task" | "user"), lazy_edges (bool:
// successors are generated with a state check only and the edge parent -> node is checked when the node is
// popped; an invalid edge re-parents the node from its best other offer; every edge of a returned path is
// checked; see docs/search_core.md).

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl_mgs/lattice/EdgeCostKind.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/MotionPrimitive.h>
#include <ompl_mgs/lattice/TaskSpaceProvider.h>
#include <ompl_mgs/search/Heuristic.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/LazyEdges.h>
#include <ompl_mgs/search/SearchRecords.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mgs
{
    class LatticePlannerBase : public ompl::base::Planner
    {
      public:
        LatticePlannerBase(const ompl::base::SpaceInformationPtr& si, const std::string& name);
        ~LatticePlannerBase() override;

        /// Builds the lattice; throws InputError when the space cannot be represented or a parameter is bad.
        void setup() override;
        /// Frees every node and search record; the planner stays set up.
        void clear() override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        using ompl::base::Planner::solve;  // keep solve(seconds) visible
        void getPlannerData(ompl::base::PlannerData& data) const override;

        void setResolution(const std::string& resolution);
        const std::string& getResolution() const { return resolution_; }
        void setLongSteps(int steps);
        int getLongSteps() const { return longSteps_; }
        void setShortSteps(int steps);
        int getShortSteps() const { return shortSteps_; }
        void setAdaptiveThreshold(double threshold);
        double getAdaptiveThreshold() const { return adaptiveThreshold_; }
        void setEdgeCost(const std::string& kind);
        std::string getEdgeCost() const { return toString(edgeCost_); }
        void setMaxNodes(unsigned int maxNodes);
        unsigned int getMaxNodes() const { return maxNodes_; }
        void setGoalThreshold(double threshold);
        double getGoalThreshold() const { return goalThreshold_; }
        void setHeuristicName(const std::string& name);
        const std::string& getHeuristicName() const { return heuristicName_; }
        void setReopen(bool reopen);
        bool getReopen() const { return reopen_; }
        /// Lazy edge evaluation (see the header comment); changing it restarts the search.
        void setLazyEdges(bool lazy);
        bool getLazyEdges() const { return lazyEdges_; }

        /// Replaces the single-joint primitives by a user set (e.g. the 8-connected moves of a grid);
        /// an empty set restores the single-joint ones.
        void setPrimitives(std::vector<MotionPrimitive> primitives);
        /// End-effector positions: enables heuristic "task" and a task-space adaptive threshold (metres).
        void setTaskSpaceProvider(std::shared_ptr<const TaskSpaceProvider> provider);
        /// A user heuristic (cost-to-go in edge-cost units); selects heuristic "user".
        void setHeuristic(std::function<double(const ompl::base::State*)> heuristic);

        const LatticeGraph* graph() const { return graph_.get(); }
        std::uint64_t expansions() const { return expansions_; }
        std::uint64_t generated() const { return graph_ ? graph_->generated() : 0; }
        std::uint64_t motionChecks() const { return graph_ ? graph_->motionChecks() : 0; }
        /// State checks of lazy expansion (eager expansion checks states inside the motion checks).
        std::uint64_t stateChecks() const { return graph_ ? graph_->stateChecks() : 0; }
        /// Edges found invalid when checked lazily.
        std::uint64_t lazyInvalidEdges() const { return lazyInvalid_; }

      protected:
        /// The queue of a derived planner: insert or re-key id (records_ holds its g, heuristic(id) its h).
        virtual void pushOpen(NodeId id) = 0;
        virtual bool openEmpty() const = 0;
        virtual NodeId popBest() = 0;
        virtual void clearOpen() = 0;

        /// Builds the graph for the current parameters (called by setup() and when a parameter changed).
        void configure();
        /// First call of a search: start, goals and heuristics. Returns false with status set on failure.
        bool beginSearch(const ompl::base::PlannerTerminationCondition& ptc,
                         ompl::base::PlannerStatus& status);
        /// Cached admissible heuristic / the task-space (focal) heuristic of a node.
        double heuristic(NodeId id);
        double focalHeuristic(NodeId id);
        bool hasTaskSpace() const { return taskSpace_ != nullptr; }
        /// True when id ends a search: an exact goal node, or a state satisfying a goal without goal states.
        bool isGoal(NodeId id) const;
        /// Adds the path from the start to id to the problem definition.
        void publishSolution(NodeId id);
        /// Marks the search to be restarted at the next solve() (a parameter changed).
        void invalidate();

        std::unique_ptr<LatticeGraph> graph_;
        SearchRecords records_;
        NodeId startNode_ = INVALID_NODE;
        NodeId solutionNode_ = INVALID_NODE;
        bool searchStarted_ = false;
        std::atomic<std::uint64_t> expansions_{0};  // read by the progress property from another thread

      private:
        std::string resolution_;
        int longSteps_ = 7;
        int shortSteps_ = 4;
        double adaptiveThreshold_ = -1.0;
        EdgeCostKind edgeCost_ = EdgeCostKind::Length;
        unsigned int maxNodes_ = 2000000;
        double goalThreshold_ = -1.0;
        std::string heuristicName_ = "joint";
        bool reopen_ = false;
        bool lazyEdges_ = true;
        std::vector<MotionPrimitive> userPrimitives_;
        std::shared_ptr<const TaskSpaceProvider> taskSpace_;
        std::function<double(const ompl::base::State*)> userHeuristic_;
        bool configured_ = false;
        // The problem the current search belongs to: a new problem definition restarts the search.
        ompl::base::ProblemDefinitionPtr searchProblem_;

        // Goals: exact states (GoalState(s), sampleable regions) become nodes; regions without samples are
        // recognised by isSatisfied on expansion.
        bool exactGoalsOnly_ = true;
        const ompl::base::GoalRegion* goalRegion_ = nullptr;
        std::unique_ptr<Heuristic> heuristic_;
        std::unique_ptr<Heuristic> focalHeuristic_;
        std::vector<double> hCache_;
        std::vector<double> focalCache_;

        // Lazy edges: known edge states and offers; the helpers return false when u must not be expanded.
        LazyEdges lazy_;
        std::uint64_t lazyInvalid_ = 0;
        bool checkParentEdge(NodeId u);
        void reparent(NodeId u);
        bool verifyPath(NodeId goal);
        void expandLazy(NodeId u, const ompl::base::PlannerTerminationCondition& ptc, bool& interrupted);
    };
}  // namespace ompl_mgs
