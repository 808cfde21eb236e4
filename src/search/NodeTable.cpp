#include <ompl_mgs/search/NodeTable.h>

#include <ompl_mgs/InputError.h>

#include <cstring>

namespace ompl_mgs
{
    namespace
    {
        std::uint64_t mix(std::uint64_t x)
        {
            // splitmix64 finaliser: spreads nearby coordinates over the whole table.
            x ^= x >> 30;
            x *= 0xbf58476d1ce4e5b9ULL;
            x ^= x >> 27;
            x *= 0x94d049bb133111ebULL;
            x ^= x >> 31;
            return x;
        }
    }  // namespace

    NodeTable::NodeTable(ompl::base::SpaceInformationPtr si, unsigned int dimension)
      : si_(std::move(si)), dimension_(dimension)
    {
        if (dimension_ == 0)
            throw InputError("NodeTable", "dimension must be > 0");
        slots_.assign(1024, INVALID_NODE);
    }

    NodeTable::~NodeTable() { clear(); }

    std::uint64_t NodeTable::hash(const LatticeCoord* coords) const
    {
        std::uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (unsigned int i = 0; i < dimension_; ++i)
            h = mix(h ^ static_cast<std::uint32_t>(coords[i]));
        return h;
    }

    bool NodeTable::equal(NodeId id, const LatticeCoord* coords) const
    {
        return std::memcmp(this->coords(id), coords, sizeof(LatticeCoord) * dimension_) == 0;
    }

    NodeId NodeTable::find(const LatticeCoord* coords) const
    {
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = hash(coords) & mask;; i = (i + 1) & mask)
        {
            const NodeId id = slots_[i];
            if (id == INVALID_NODE)
                return INVALID_NODE;
            if (equal(id, coords))
                return id;
        }
    }

    void NodeTable::grow()
    {
        std::vector<NodeId> old(slots_.size() * 2, INVALID_NODE);
        old.swap(slots_);
        const std::size_t mask = slots_.size() - 1;
        for (NodeId id : old)
        {
            if (id == INVALID_NODE)
                continue;
            std::size_t i = hash(coords(id)) & mask;
            while (slots_[i] != INVALID_NODE)
                i = (i + 1) & mask;
            slots_[i] = id;
        }
    }

    NodeId NodeTable::add(const LatticeCoord* coords, const double* values, const ompl::base::State* state,
                          bool hashed)
    {
        if (states_.size() >= std::size_t(INVALID_NODE) - 1)
            throw InputError("NodeTable", "too many nodes for 32-bit ids");
        const auto id = static_cast<NodeId>(states_.size());
        coords_.insert(coords_.end(), coords, coords + dimension_);
        values_.insert(values_.end(), values, values + dimension_);
        states_.push_back(si_->cloneState(state));
        onLattice_.push_back(hashed ? 1 : 0);
        if (hashed)
        {
            // Load factor at most one half keeps probe sequences short.
            if (2 * (hashed_ + 1) > slots_.size())
                grow();
            const std::size_t mask = slots_.size() - 1;
            std::size_t i = hash(coords) & mask;
            while (slots_[i] != INVALID_NODE)
                i = (i + 1) & mask;
            slots_[i] = id;
            ++hashed_;
        }
        return id;
    }

    NodeId NodeTable::addLatticeNode(const LatticeCoord* coords, const double* values,
                                     const ompl::base::State* state)
    {
        return add(coords, values, state, true);
    }

    NodeId NodeTable::addOffLatticeNode(const LatticeCoord* coords, const double* values,
                                        const ompl::base::State* state)
    {
        return add(coords, values, state, false);
    }

    void NodeTable::clear()
    {
        for (ompl::base::State* s : states_)
            si_->freeState(s);
        states_.clear();
        coords_.clear();
        values_.clear();
        onLattice_.clear();
        slots_.assign(1024, INVALID_NODE);
        hashed_ = 0;
    }

    std::size_t NodeTable::memoryBytes() const
    {
        return coords_.capacity() * sizeof(LatticeCoord) + values_.capacity() * sizeof(double) +
               states_.capacity() * (sizeof(void*) + si_->getStateSpace()->getSerializationLength()) +
               onLattice_.capacity() + slots_.capacity() * sizeof(NodeId);
    }
}  // namespace ompl_mgs
