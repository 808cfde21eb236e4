#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/LatticeGraph.h>

#include <algorithm>

namespace ompl_mgs
{
    LatticeGraph::LatticeGraph(std::shared_ptr<Lattice> lattice, PrimitiveSet primitives,
                               LatticeGraphOptions options)
        : si_(lattice ? lattice->spaceInformation() : nullptr),
          lattice_(std::move(lattice)),
          primitives_(std::move(primitives)),
          options_(std::move(options)),
          adaptive_(lattice_.get(), options_.adaptiveThreshold, options_.taskSpace),
          nodes_(si_, lattice_ ? lattice_->dimension() : 1)
    {
        if (!lattice_)
            throw InputError("LatticeGraph", "no lattice");
        if (primitives_.size() == 0)
            throw InputError("LatticeGraph", "no motion primitives");
        scratch_ = si_->allocState();
        coords_.resize(lattice_->dimension());
        base_.resize(lattice_->dimension());
        values_.resize(lattice_->dimension());
        moved_.resize(lattice_->dimension());
    }

    LatticeGraph::~LatticeGraph()
    {
        si_->freeState(scratch_);
    }

    NodeId LatticeGraph::reset(const ompl::base::State* start)
    {
        nodes_.clear();
        validity_.clear();
        goals_.clear();
        goalPositions_.clear();
        edges_.clear();
        adaptive_.clearAnchors();
        motionChecks_ = 0;
        stateChecks_ = 0;
        generated_ = 0;
        invalidNodes_ = 0;
        capReached_ = false;
        lattice_->setOrigin(start);
        std::fill(coords_.begin(), coords_.end(), 0);
        lattice_->readValues(start, values_.data());
        const NodeId id = addNode(true, values_.data(), start, NodeValidity::Valid);
        adaptive_.addAnchor(start, values_.data());
        return id;
    }

    NodeId LatticeGraph::addNode(bool onLattice, const double* values, const ompl::base::State* state,
                                 NodeValidity validity)
    {
        const NodeId id = onLattice ? nodes_.addLatticeNode(coords_.data(), values, state)
                                    : nodes_.addOffLatticeNode(coords_.data(), values, state);
        validity_.push_back(validity);
        if (validity == NodeValidity::Invalid)
            ++invalidNodes_;
        return id;
    }

    bool LatticeGraph::checkState(const ompl::base::State* state)
    {
        ++stateChecks_;
        // The lattice knows the bounds of RealVector axes only; the space is the authority.
        return si_->satisfiesBounds(state) && si_->isValid(state);
    }

    NodeId LatticeGraph::addGoal(const ompl::base::State* goal)
    {
        lattice_->readValues(goal, values_.data());
        lattice_->nearestCoords(values_.data(), coords_.data());
        NodeId id = INVALID_NODE;
        if (lattice_->isLatticePoint(values_.data(), coords_.data()))
        {
            id = nodes_.find(coords_.data());
            // The goal state itself is stored (not the recomputed lattice values): a path ends exactly on it.
            if (id == INVALID_NODE)
                id = addNode(true, values_.data(), goal, NodeValidity::Valid);
        }
        else
            id = addNode(false, values_.data(), goal, NodeValidity::Valid);
        if (!isGoalNode(id))
        {
            goals_.push_back(id);
            if (options_.taskSpace && options_.snapDistance > 0.0)
            {
                std::array<double, 3> p{};
                options_.taskSpace->endEffectorPosition(goal, p.data());
                goalPositions_.push_back(p);
            }
        }
        adaptive_.addAnchor(goal, nodes_.values(id));
        return id;
    }

    NodeId LatticeGraph::nodeForState(const ompl::base::State* state)
    {
        lattice_->readValues(state, values_.data());
        lattice_->nearestCoords(values_.data(), coords_.data());
        const bool onLattice = lattice_->isLatticePoint(values_.data(), coords_.data());
        if (onLattice)
        {
            const NodeId existing = nodes_.find(coords_.data());
            if (existing != INVALID_NODE)
                return existing;
        }
        else
        {
            // A goal state (MGS's goal roots) is the goal node itself, not a copy beside it: the searches
            // then know it as a goal wherever it goes.
            for (const NodeId goal : goals_)
                if (std::equal(values_.begin(), values_.end(), nodes_.values(goal)))
                    return goal;
        }
        const NodeValidity validity = checkState(state) ? NodeValidity::Valid : NodeValidity::Invalid;
        // The exact state is stored, also for a lattice point (no rounding of roots).
        return addNode(onLattice, values_.data(), state, validity);
    }

    NodeId LatticeGraph::latticeNodeAtScratch()
    {
        const NodeId existing = nodes_.find(coords_.data());
        if (existing != INVALID_NODE)
            return existing;
        if (nodes_.size() >= options_.maxNodes)
        {
            capReached_ = true;
            return INVALID_NODE;
        }
        lattice_->coordsToValues(coords_.data(), values_.data());
        lattice_->writeValues(values_.data(), scratch_);
        NodeValidity verdict = NodeValidity::Unknown;
        if (!options_.lazyStates)
            verdict = checkState(scratch_) ? NodeValidity::Valid : NodeValidity::Invalid;
        if (verdict != NodeValidity::Invalid)
            ++generated_;
        return addNode(true, values_.data(), scratch_, verdict);
    }

    bool LatticeGraph::checkNode(NodeId id)
    {
        if (validity_[id] == NodeValidity::Unknown)
            setVerdict(id, checkState(nodes_.state(id)) ? NodeValidity::Valid : NodeValidity::Invalid);
        return valid(id);
    }

    bool LatticeGraph::withinSnap(const double* p, std::size_t k) const
    {
        const auto& g = goalPositions_[k];
        const double dx = p[0] - g[0], dy = p[1] - g[1], dz = p[2] - g[2];
        return dx * dx + dy * dy + dz * dz <= options_.snapDistance * options_.snapDistance;
    }

    bool LatticeGraph::isGoalNode(NodeId id) const
    {
        return std::find(goals_.begin(), goals_.end(), id) != goals_.end();
    }

    double LatticeGraph::connectionCost(NodeId a, NodeId b) const
    {
        if (nodes_.onLattice(a) && nodes_.onLattice(b))
        {
            const LatticeCoord* ca = nodes_.coords(a);
            const LatticeCoord* cb = nodes_.coords(b);
            for (std::size_t i = 0; i < primitives_.size(); ++i)
            {
                if (!lattice_->applyDelta(ca, primitives_.delta(i), moved_.data()))
                    continue;
                if (std::equal(moved_.begin(), moved_.end(), cb))
                    return primitives_.cost(i);
            }
        }
        return straightCost(a, b);
    }
}  // namespace ompl_mgs
