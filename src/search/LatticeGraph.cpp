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
          nodes_(si_, lattice_ ? lattice_->dimension() : 1),
          invalid_(si_, lattice_ ? lattice_->dimension() : 1)
    {
        if (!lattice_)
            throw InputError("LatticeGraph", "no lattice");
        if (primitives_.size() == 0)
            throw InputError("LatticeGraph", "no motion primitives");
        scratch_ = si_->allocState();
        coords_.resize(lattice_->dimension());
        values_.resize(lattice_->dimension());
    }

    LatticeGraph::~LatticeGraph()
    {
        si_->freeState(scratch_);
    }

    NodeId LatticeGraph::reset(const ompl::base::State* start)
    {
        nodes_.clear();
        goals_.clear();
        adaptive_.clearAnchors();
        motionChecks_ = 0;
        generated_ = 0;
        stateChecks_ = 0;
        capReached_ = false;
        invalid_.clear();
        lattice_->setOrigin(start);
        std::fill(coords_.begin(), coords_.end(), 0);
        lattice_->readValues(start, values_.data());
        const NodeId id = nodes_.addLatticeNode(coords_.data(), values_.data(), start);
        adaptive_.addAnchor(start, values_.data());
        return id;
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
                id = nodes_.addLatticeNode(coords_.data(), values_.data(), goal);
        }
        else
            id = nodes_.addOffLatticeNode(coords_.data(), values_.data(), goal);
        if (!isGoalNode(id))
            goals_.push_back(id);
        adaptive_.addAnchor(goal, nodes_.values(id));
        return id;
    }

    bool LatticeGraph::isGoalNode(NodeId id) const
    {
        return std::find(goals_.begin(), goals_.end(), id) != goals_.end();
    }
}  // namespace ompl_mgs
