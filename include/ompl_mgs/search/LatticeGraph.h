#pragma once
// The implicit graph of a lattice: the shared NodeTable, the primitive set with the adaptive rule,
// whole-motion validity checks (si->checkMotion at the space's resolution, counted) and the straight
// connection to exact goal states. It holds no search state: expand() asks the caller, per candidate edge,
// whether the edge could improve its records before paying for a motion check, so one graph serves any number
// of searches (weighted A*, focal search, every MGS sub-graph) with their own SearchRecords.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/lattice/AdaptivePrimitiveRule.h>
#include <ompl_mgs/lattice/Lattice.h>
#include <ompl_mgs/lattice/PrimitiveSet.h>
#include <ompl_mgs/search/NodeTable.h>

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
        /// No node is created beyond this count (capReached() tells).
        std::size_t maxNodes = 2000000;
    };

    class LatticeGraph
    {
      public:
        LatticeGraph(std::shared_ptr<Lattice> lattice, PrimitiveSet primitives, LatticeGraphOptions options);
        ~LatticeGraph();
        LatticeGraph(const LatticeGraph&) = delete;
        LatticeGraph& operator=(const LatticeGraph&) = delete;

        /// Forgets every node, puts the lattice origin at start and adds it as node 0.
        NodeId reset(const ompl::base::State* start);
        /// Adds an exact goal state: the lattice node itself when the state is a lattice point, otherwise an
        /// off-lattice node reached by straight connections. Returns its id.
        NodeId addGoal(const ompl::base::State* goal);
        bool isGoalNode(NodeId id) const;
        const std::vector<NodeId>& goalNodes() const { return goals_; }

        /// Straight motion check between two states (counted in motionChecks()).
        bool checkMotion(const ompl::base::State* from, const ompl::base::State* to)
        {
            ++motionChecks_;
            return si_->checkMotion(from, to);
        }
        /// Cost of a straight connection between two nodes, in the primitives' cost units.
        double connectionCost(NodeId a, NodeId b) const
        {
            return lattice_->distance(nodes_.values(a), nodes_.values(b)) * primitives_.costPerLength();
        }

        /// Generates the successors of u. For each candidate edge (v, cost) wants(v, cost) is asked first
        /// (v == INVALID_NODE for a node not created yet); only then is the motion checked, and for a valid
        /// motion the node is created if needed and take(v, cost) called. Returns false when ptc stopped it
        /// before all edges were generated (the caller must expand u again later).
        template <class Wants, class Take>
        bool expand(NodeId u, const ompl::base::PlannerTerminationCondition& ptc, Wants&& wants, Take&& take);

        /// Lazy variant (lazy_edges): generates the successors of u checking only their states (each lattice
        /// point once: invalid ones are remembered apart, not as nodes), never the motions. offer(v, cost)
        /// is called for every valid successor, existing or new; the caller checks the edge later. Returns
        /// false when ptc stopped it.
        template <class Offer>
        bool expandLazy(NodeId u, const ompl::base::PlannerTerminationCondition& ptc, Offer&& offer);

        Lattice& lattice() { return *lattice_; }
        const Lattice& lattice() const { return *lattice_; }
        const std::shared_ptr<Lattice>& latticePtr() const { return lattice_; }
        const PrimitiveSet& primitives() const { return primitives_; }
        const NodeTable& nodes() const { return nodes_; }
        const LatticeGraphOptions& options() const { return options_; }
        const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }

        std::uint64_t motionChecks() const { return motionChecks_; }
        std::uint64_t generated() const { return generated_; }
        /// State validity checks made by expandLazy (eager expansion checks states inside checkMotion).
        std::uint64_t stateChecks() const { return stateChecks_; }
        bool capReached() const { return capReached_; }

      private:
        ompl::base::SpaceInformationPtr si_;
        std::shared_ptr<Lattice> lattice_;
        PrimitiveSet primitives_;
        LatticeGraphOptions options_;
        AdaptivePrimitiveRule adaptive_;
        NodeTable nodes_;
        std::vector<NodeId> goals_;
        ompl::base::State* scratch_;
        std::vector<LatticeCoord> coords_;
        std::vector<double> values_;
        std::uint64_t motionChecks_ = 0;
        std::uint64_t generated_ = 0;
        std::uint64_t stateChecks_ = 0;
        bool capReached_ = false;
        // Lattice points whose state expandLazy found invalid (looked up, never searched).
        NodeTable invalid_;

        /// The successor loop both expansions share (adaptive rule, ptc polled before every edge): for each
        /// primitive applicable at u, onPrimitive(cost) with the target's coordinates in coords_; then
        /// onGoal(goal, cost) for each other goal within goalThreshold. False when ptc stopped it.
        template <class OnPrimitive, class OnGoal>
        bool forEachSuccessor(NodeId u, const ompl::base::PlannerTerminationCondition& ptc,
                              OnPrimitive&& onPrimitive, OnGoal&& onGoal);
        /// Writes the values and the state of the lattice point in coords_ to values_ and scratch_.
        void writeCandidateState();
        /// Adds the lattice point in coords_ (written by writeCandidateState) as a node; INVALID_NODE and
        /// capReached() once maxNodes is reached.
        NodeId addCandidateNode();
    };

    template <class OnPrimitive, class OnGoal>
    bool LatticeGraph::forEachSuccessor(NodeId u, const ompl::base::PlannerTerminationCondition& ptc,
                                        OnPrimitive&& onPrimitive, OnGoal&& onGoal)
    {
        const ompl::base::State* from = nodes_.state(u);
        const bool useShort = primitives_.hasShort() && adaptive_.useShort(from, nodes_.values(u));
        for (std::size_t p = 0; p < primitives_.size(); ++p)
        {
            if (primitives_.isShort(p) && !useShort)
                continue;
            if (ptc())
                return false;
            // nodes_ may reallocate when a node is added: take the coordinates of u afresh each time.
            if (lattice_->applyDelta(nodes_.coords(u), primitives_.delta(p), coords_.data()))
                onPrimitive(primitives_.cost(p));
        }
        for (NodeId goal : goals_)
        {
            if (goal == u)
                continue;
            if (ptc())
                return false;
            const double d = lattice_->distance(nodes_.values(u), nodes_.values(goal));
            if (d > options_.goalThreshold)
                continue;
            onGoal(goal, d * primitives_.costPerLength());
        }
        return true;
    }

    inline void LatticeGraph::writeCandidateState()
    {
        lattice_->coordsToValues(coords_.data(), values_.data());
        lattice_->writeValues(values_.data(), scratch_);
    }

    inline NodeId LatticeGraph::addCandidateNode()
    {
        if (nodes_.size() >= options_.maxNodes)
        {
            capReached_ = true;
            return INVALID_NODE;
        }
        ++generated_;
        return nodes_.addLatticeNode(coords_.data(), values_.data(), scratch_);
    }

    template <class Wants, class Take>
    bool LatticeGraph::expand(NodeId u, const ompl::base::PlannerTerminationCondition& ptc, Wants&& wants,
                              Take&& take)
    {
        auto onPrimitive = [&](double cost)
        {
            NodeId v = nodes_.find(coords_.data());
            if (v != INVALID_NODE)
            {
                if (wants(v, cost) && checkMotion(nodes_.state(u), nodes_.state(v)))
                    take(v, cost);
                return;
            }
            if (!wants(INVALID_NODE, cost))
                return;
            writeCandidateState();
            // The lattice knows the bounds of RealVector axes only; the space is the authority.
            if (!si_->satisfiesBounds(scratch_) || !checkMotion(nodes_.state(u), scratch_))
                return;
            v = addCandidateNode();
            if (v != INVALID_NODE)
                take(v, cost);
        };
        auto onGoal = [&](NodeId goal, double cost)
        {
            if (wants(goal, cost) && checkMotion(nodes_.state(u), nodes_.state(goal)))
                take(goal, cost);
        };
        return forEachSuccessor(u, ptc, onPrimitive, onGoal);
    }

    template <class Offer>
    bool LatticeGraph::expandLazy(NodeId u, const ompl::base::PlannerTerminationCondition& ptc, Offer&& offer)
    {
        auto onPrimitive = [&](double cost)
        {
            NodeId v = nodes_.find(coords_.data());
            if (v == INVALID_NODE)
            {
                writeCandidateState();
                if (invalid_.find(coords_.data()) != INVALID_NODE)
                    return;
                ++stateChecks_;
                if (!si_->satisfiesBounds(scratch_) || !si_->isValid(scratch_))
                {
                    invalid_.addLatticeNode(coords_.data(), values_.data(), scratch_);
                    return;
                }
                v = addCandidateNode();
                if (v == INVALID_NODE)
                    return;
            }
            offer(v, cost);
        };
        return forEachSuccessor(u, ptc, onPrimitive, offer);
    }
}  // namespace ompl_mgs
