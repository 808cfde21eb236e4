#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/detail/HashMix.h>
#include <ompl_mgs/search/detail/NodeTable.h>

namespace ompl_mgs
{
    namespace
    {
        constexpr std::uint64_t EMPTY_SLOT = ~std::uint64_t(0);

        std::uint64_t slotOf(NodeId id, std::uint64_t hash)
        {
            return (hash & 0xffffffff00000000ULL) | id;
        }
        NodeId idOf(std::uint64_t slot)
        {
            return static_cast<NodeId>(slot & 0xffffffffULL);
        }
    }  // namespace

    NodeTable::NodeTable(ompl::base::SpaceInformationPtr si, unsigned int dimension)
        : si_(std::move(si)), dimension_(dimension)
    {
        if (dimension_ == 0)
            throw InputError("NodeTable", "dimension must be > 0");
        slots_.assign(1024, EMPTY_SLOT);
    }

    NodeTable::~NodeTable()
    {
        clear();
    }

    std::uint64_t NodeTable::hash(const LatticeCoord* coords) const
    {
        std::uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (unsigned int i = 0; i < dimension_; ++i)
            h = detail::mix64(h ^ static_cast<std::uint32_t>(coords[i]));
        return h;
    }

    bool NodeTable::equal(NodeId id, const LatticeCoord* coords) const
    {
        const LatticeCoord* c = this->coords(id);
        for (unsigned int i = 0; i < dimension_; ++i)
            if (c[i] != coords[i])
                return false;
        return true;
    }

    NodeId NodeTable::find(const LatticeCoord* coords) const
    {
        const std::size_t mask = slots_.size() - 1;
        const std::uint64_t h = hash(coords);
        const std::uint64_t tag = h & 0xffffffff00000000ULL;
        for (std::size_t i = h & mask;; i = (i + 1) & mask)
        {
            const std::uint64_t slot = slots_[i];
            if (slot == EMPTY_SLOT)
                return INVALID_NODE;
            if ((slot & 0xffffffff00000000ULL) == tag && equal(idOf(slot), coords))
                return idOf(slot);
        }
    }

    void NodeTable::grow()
    {
        std::vector<std::uint64_t> old(slots_.size() * 2, EMPTY_SLOT);
        old.swap(slots_);
        const std::size_t mask = slots_.size() - 1;
        for (std::uint64_t slot : old)
        {
            if (slot == EMPTY_SLOT)
                continue;
            std::size_t i = hash(coords(idOf(slot))) & mask;
            while (slots_[i] != EMPTY_SLOT)
                i = (i + 1) & mask;
            slots_[i] = slot;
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
            const std::uint64_t h = hash(coords);
            std::size_t i = h & mask;
            while (slots_[i] != EMPTY_SLOT)
                i = (i + 1) & mask;
            slots_[i] = slotOf(id, h);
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
        slots_.assign(1024, EMPTY_SLOT);
        hashed_ = 0;
    }

    std::size_t NodeTable::memoryBytes() const
    {
        return coords_.capacity() * sizeof(LatticeCoord) + values_.capacity() * sizeof(double) +
               states_.capacity() * (sizeof(void*) + si_->getStateSpace()->getSerializationLength()) +
               onLattice_.capacity() + slots_.capacity() * sizeof(std::uint64_t);
    }
}  // namespace ompl_mgs
