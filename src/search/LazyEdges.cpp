#include <ompl_mgs/search/LazyEdges.h>

#include <algorithm>

namespace ompl_mgs
{
    namespace
    {
        constexpr std::uint64_t EMPTY_KEY = ~std::uint64_t(0);
        constexpr std::uint32_t NO_ENTRY = ~std::uint32_t(0);

        std::uint64_t mix(std::uint64_t x)
        {
            x ^= x >> 33;
            x *= 0xff51afd7ed558ccdULL;
            x ^= x >> 33;
            x *= 0xc4ceb9fe1a85ec53ULL;
            x ^= x >> 33;
            return x;
        }
    }  // namespace

    LazyEdges::LazyEdges()
    {
        clear();
    }

    void LazyEdges::clear()
    {
        keys_.assign(1024, EMPTY_KEY);
        states_.assign(1024, EdgeState::Unknown);
        used_ = 0;
        head_.clear();
        offers_.clear();
    }

    EdgeState LazyEdges::state(NodeId from, NodeId to) const
    {
        const std::uint64_t k = key(from, to);
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t i = mix(k) & mask;; i = (i + 1) & mask)
        {
            if (keys_[i] == k)
                return states_[i];
            if (keys_[i] == EMPTY_KEY)
                return EdgeState::Unknown;
        }
    }

    void LazyEdges::grow()
    {
        std::vector<std::uint64_t> oldKeys(keys_.size() * 2, EMPTY_KEY);
        std::vector<EdgeState> oldStates(keys_.size() * 2, EdgeState::Unknown);
        oldKeys.swap(keys_);
        oldStates.swap(states_);
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t j = 0; j < oldKeys.size(); ++j)
        {
            if (oldKeys[j] == EMPTY_KEY)
                continue;
            std::size_t i = mix(oldKeys[j]) & mask;
            while (keys_[i] != EMPTY_KEY)
                i = (i + 1) & mask;
            keys_[i] = oldKeys[j];
            states_[i] = oldStates[j];
        }
    }

    void LazyEdges::setState(NodeId from, NodeId to, EdgeState state)
    {
        if (2 * (used_ + 1) > keys_.size())
            grow();
        const std::uint64_t k = key(from, to);
        const std::size_t mask = keys_.size() - 1;
        std::size_t i = mix(k) & mask;
        while (keys_[i] != EMPTY_KEY && keys_[i] != k)
            i = (i + 1) & mask;
        if (keys_[i] == EMPTY_KEY)
        {
            keys_[i] = k;
            ++used_;
        }
        states_[i] = state;
    }

    void LazyEdges::offer(NodeId to, NodeId from, double g, double cost)
    {
        if (to >= head_.size())
            head_.resize(std::max<std::size_t>(std::size_t(to) + 1, head_.size() * 3 / 2 + 64), NO_ENTRY);
        offers_.push_back(Entry{from, head_[to], g, cost});
        head_[to] = static_cast<std::uint32_t>(offers_.size() - 1);
    }

    EdgeState LazyEdges::stateEither(NodeId a, NodeId b) const
    {
        const EdgeState ab = state(a, b);
        const EdgeState ba = state(b, a);
        if (ab == EdgeState::Invalid || ba == EdgeState::Invalid)
            return EdgeState::Invalid;
        return ab == EdgeState::Valid || ba == EdgeState::Valid ? EdgeState::Valid : EdgeState::Unknown;
    }

    bool LazyEdges::best(NodeId to, Offer& out, const LazyEdges& states, bool either) const
    {
        if (to >= head_.size())
            return false;
        bool found = false;
        for (std::uint32_t e = head_[to]; e != NO_ENTRY; e = offers_[e].next)
        {
            const Entry& entry = offers_[e];
            if (found && !(entry.g < out.g))
                continue;
            if ((either ? states.stateEither(entry.from, to) : states.state(entry.from, to)) ==
                EdgeState::Invalid)
                continue;
            out = Offer{entry.from, entry.g, entry.cost};
            found = true;
        }
        return found;
    }
}  // namespace ompl_mgs
