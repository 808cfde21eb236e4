#pragma once
// The implicit graph of a lattice for one query, shared by every search over it (weighted A*, focal search,
// each MGS sub-graph); it holds no search state, each search keeps its own records.
//  - Nodes: the NodeTable (coordinates, values, OMPL state, once per node) and one validity verdict per node.
//    A lattice point's state is checked once: when it first becomes a node, or with lazyStates when a motion
//    into it is first checked; invalid points stay in the table (and count towards max_nodes), so no state is
//    ever checked twice.
//  - The start (node 0, the lattice origin), exact goals, and nodes for other states (MGS roots), which are
//    lattice nodes when they are lattice points and off-lattice nodes otherwise.
//  - Successors: the primitives (short ones where the adaptive rule says so), the step of an off-lattice node
//    onto its nearest lattice point, and straight connections to exact goals.
//  - Motion checks (si->checkMotion at the space's resolution), counted, with the verdict of every checked
//    edge kept in EdgeValidity for the lazy searches.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/lattice/AdaptivePrimitiveRule.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/PrimitiveSet.h>
#include <ompl_mgs/search/EdgeValidity.h>
#include <ompl_mgs/search/detail/NodeTable.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    struct LatticeGraphOptions
    {
        /// Short primitives within this distance of the start or a goal (joint space, or metres with a
        /// TaskSpaceProvider); 0 disables them.
        double adaptiveThreshold = 0.0;
        std::shared_ptr<const TaskSpaceProvider> taskSpace;
        /// Straight motions to an exact goal state are tried from nodes within this joint-space distance.
        double goalThreshold = 0.0;
        /// ... and, with a TaskSpaceProvider, from nodes whose end effector is within this many metres of the
        /// goal state's (snap to the goal: the arm may be far from the goal configuration in joint space
        /// while the hand is already there); 0 = off.
        double snapDistance = 0.0;
        /// No node is created beyond this count (capReached() tells).
        std::size_t maxNodes = 2000000;
        /// Lazy state validity: a new lattice node's state is not checked when it is created (its verdict
        /// stays Unknown) but when a search first checks a motion into it, so successors that are never
        /// expanded cost no check at all.
        bool lazyStates = false;
    };

    enum class NodeValidity : unsigned char
    {
        Unknown = 0,
        Valid = 1,
        Invalid = 2
    };

    /// What kind of edge a successor is reached by.
    enum class SuccessorKind : unsigned char
    {
        Primitive,       ///< a motion primitive (its cost; from an off-lattice node, straightCost)
        LatticeStep,     ///< from an off-lattice node onto its nearest lattice point (straightCost)
        GoalConnection,  ///< the straight motion to an exact goal (straightCost)
    };

    /// Which exact goals a search connects to straight.
    enum class GoalConnections : unsigned char
    {
        None,        ///< none (MGS connect searches)
        OffLattice,  ///< goals that are not lattice points (MGS's anchor; lattice goals are met by
                     ///< primitives)
        All,         ///< every goal within the threshold (weighted A*, focal search)
    };

    class LatticeGraph
    {
      public:
        LatticeGraph(std::shared_ptr<Lattice> lattice, PrimitiveSet primitives, LatticeGraphOptions options);
        ~LatticeGraph();
        LatticeGraph(const LatticeGraph&) = delete;
        LatticeGraph& operator=(const LatticeGraph&) = delete;

        /// Forgets every node and edge verdict, puts the lattice origin at start and adds it as node 0.
        NodeId reset(const ompl::base::State* start);
        /// Adds an exact goal state (valid, as the planner's input states are): the lattice node itself when
        /// the state is a lattice point, otherwise an off-lattice node. Returns its id.
        NodeId addGoal(const ompl::base::State* goal);
        /// The node of any other state (an MGS root): the existing lattice node when it is one, the goal
        /// node when it is a goal state (added by addGoal), otherwise a new node holding the exact state,
        /// whose validity is checked now (counted).
        NodeId nodeForState(const ompl::base::State* state);
        bool isGoalNode(NodeId id) const;
        const std::vector<NodeId>& goalNodes() const { return goals_; }
        NodeId startNode() const { return 0; }

        bool valid(NodeId id) const { return validity_[id] == NodeValidity::Valid; }
        bool invalid(NodeId id) const { return validity_[id] == NodeValidity::Invalid; }
        NodeValidity validity(NodeId id) const { return validity_[id]; }
        /// The state's verdict, checking it now (counted) if it is not known yet.
        bool checkNode(NodeId id);

        /// Straight motion check between two nodes (counted in motionChecks()). A valid motion proves both
        /// ends valid: their verdicts are kept.
        bool checkMotion(NodeId from, NodeId to)
        {
            ++motionChecks_;
            if (!si_->checkMotion(nodes_.state(from), nodes_.state(to)))
                return false;
            setVerdict(from, NodeValidity::Valid);
            setVerdict(to, NodeValidity::Valid);
            return true;
        }
        /// Verdicts of the edges checked so far (by any search of this query).
        EdgeValidity& edges() { return edges_; }
        const EdgeValidity& edges() const { return edges_; }

        /// Cost of a straight edge that is not a primitive (connections, goal and off-lattice edges):
        /// PrimitiveSet::costPerLength() times its joint-space length, which never exceeds the lattice path
        /// between its ends, so admissible heuristics stay admissible.
        double straightCost(NodeId a, NodeId b) const
        {
            return lattice_->distance(nodes_.values(a), nodes_.values(b)) * primitives_.costPerLength();
        }
        /// As straightCost, except that a displacement of exactly one primitive costs that primitive: the
        /// same motion is never priced two ways.
        double connectionCost(NodeId a, NodeId b) const;

        /// Visits the successors of u whose states are not known invalid, creating their nodes (state checked
        /// once, or with lazyStates not yet) as needed: for an off-lattice u first its nearest lattice point,
        /// then each primitive applicable at u, then the goals `goals` selects within the goal threshold.
        /// visit(v, cost, kind); the caller checks the motion (now, or lazily). ptc is polled before every
        /// edge; false when it stopped the visit.
        template <class Visit>
        bool forEachSuccessor(NodeId u, const ompl::base::PlannerTerminationCondition& ptc,
                              GoalConnections goals, Visit&& visit);

        Lattice& lattice() { return *lattice_; }
        const Lattice& lattice() const { return *lattice_; }
        const PrimitiveSet& primitives() const { return primitives_; }
        const NodeTable& nodes() const { return nodes_; }
        const LatticeGraphOptions& options() const { return options_; }
        const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }

        std::uint64_t motionChecks() const { return motionChecks_; }
        std::uint64_t stateChecks() const { return stateChecks_; }
        /// Lattice nodes created by successor generation, less those found invalid at creation.
        std::uint64_t generated() const { return generated_; }
        /// Lattice points found invalid (they stay in the table).
        std::uint64_t invalidNodes() const { return invalidNodes_; }
        bool capReached() const { return capReached_; }

      private:
        /// The lattice node at coords_, created (and its state checked) if new; INVALID_NODE at the cap.
        NodeId latticeNodeAtScratch();
        NodeId addNode(bool onLattice, const double* values, const ompl::base::State* state,
                       NodeValidity validity);
        void setVerdict(NodeId id, NodeValidity verdict)
        {
            if (validity_[id] == NodeValidity::Unknown && verdict == NodeValidity::Invalid)
                ++invalidNodes_;
            if (validity_[id] == NodeValidity::Unknown)
                validity_[id] = verdict;
        }
        /// Checks a state as every new node's state is checked: inside the space's bounds and valid.
        bool checkState(const ompl::base::State* state);
        /// Whether u's end effector is within snapDistance of goal k's.
        bool withinSnap(const double* uPosition, std::size_t k) const;

        ompl::base::SpaceInformationPtr si_;
        std::shared_ptr<Lattice> lattice_;
        PrimitiveSet primitives_;
        LatticeGraphOptions options_;
        AdaptivePrimitiveRule adaptive_;
        NodeTable nodes_;
        std::vector<NodeValidity> validity_;
        std::vector<NodeId> goals_;
        std::vector<std::array<double, 3>> goalPositions_;  // end effector of each goal (snapDistance)
        EdgeValidity edges_;
        ompl::base::State* scratch_;
        std::vector<LatticeCoord> coords_;
        std::vector<LatticeCoord> base_;
        std::vector<double> values_;
        mutable std::vector<LatticeCoord> moved_;
        std::uint64_t motionChecks_ = 0;
        std::uint64_t stateChecks_ = 0;
        std::uint64_t generated_ = 0;
        std::uint64_t invalidNodes_ = 0;
        bool capReached_ = false;
    };

    template <class Visit>
    bool LatticeGraph::forEachSuccessor(NodeId u, const ompl::base::PlannerTerminationCondition& ptc,
                                        GoalConnections goals, Visit&& visit)
    {
        const bool offLattice = !nodes_.onLattice(u);
        // Copies: adding nodes may move the table's arrays.
        std::copy(nodes_.coords(u), nodes_.coords(u) + base_.size(), base_.begin());
        const bool useShort = primitives_.hasShort() && adaptive_.useShort(nodes_.state(u), nodes_.values(u));
        if (offLattice)
        {
            std::copy(base_.begin(), base_.end(), coords_.begin());
            const NodeId p = latticeNodeAtScratch();
            if (p != INVALID_NODE && p != u && !invalid(p))
                visit(p, straightCost(u, p), SuccessorKind::LatticeStep);
        }
        for (std::size_t i = 0; i < primitives_.size(); ++i)
        {
            if (primitives_.isShort(i) && !useShort)
                continue;
            if (ptc())
                return false;
            if (!lattice_->applyDelta(base_.data(), primitives_.delta(i), coords_.data()))
                continue;
            const NodeId v = latticeNodeAtScratch();
            if (v == INVALID_NODE || v == u || invalid(v))
                continue;
            visit(v, offLattice ? straightCost(u, v) : primitives_.cost(i), SuccessorKind::Primitive);
        }
        if (goals == GoalConnections::None)
            return true;
        // MGS's anchor always tries its off-lattice goals (they are reachable no other way), also with
        // goal_threshold 0; the single-queue searches use the threshold as given.
        const double threshold = goals == GoalConnections::OffLattice && !(options_.goalThreshold > 0.0)
                                     ? 2.0 * primitives_.longestLength()
                                     : options_.goalThreshold;
        const bool snap = options_.snapDistance > 0.0 && !goalPositions_.empty();
        double position[3] = {0.0, 0.0, 0.0};
        if (snap)
            options_.taskSpace->endEffectorPosition(nodes_.state(u), position);
        for (std::size_t k = 0; k < goals_.size(); ++k)
        {
            const NodeId goal = goals_[k];
            if (goal == u ||
                (goals == GoalConnections::OffLattice && (nodes_.onLattice(goal) || !valid(goal))))
                continue;
            if (ptc())
                return false;
            if (lattice_->distance(nodes_.values(u), nodes_.values(goal)) > threshold &&
                !(snap && withinSnap(position, k)))
                continue;
            visit(goal, straightCost(u, goal), SuccessorKind::GoalConnection);
        }
        return true;
    }
}  // namespace ompl_mgs
