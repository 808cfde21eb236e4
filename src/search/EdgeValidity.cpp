#include <ompl_mgs/search/EdgeValidity.h>
#include <ompl_mgs/search/detail/HashMix.h>

namespace ompl_mgs
{
    namespace
    {
        constexpr std::uint64_t EMPTY_KEY = ~std::uint64_t(0);
    }  // namespace

    EdgeValidity::EdgeValidity()
    {
        clear();
    }

    void EdgeValidity::clear()
    {
        keys_.assign(1024, EMPTY_KEY);
        states_.assign(1024, EdgeState::Unknown);
        used_ = 0;
    }

    EdgeState EdgeValidity::state(NodeId from, NodeId to) const
    {
        const std::uint64_t k = key(from, to);
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t i = detail::mix64(k) & mask;; i = (i + 1) & mask)
        {
            if (keys_[i] == k)
                return states_[i];
            if (keys_[i] == EMPTY_KEY)
                return EdgeState::Unknown;
        }
    }

    void EdgeValidity::grow()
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
            std::size_t i = detail::mix64(oldKeys[j]) & mask;
            while (keys_[i] != EMPTY_KEY)
                i = (i + 1) & mask;
            keys_[i] = oldKeys[j];
            states_[i] = oldStates[j];
        }
    }

    void EdgeValidity::setState(NodeId from, NodeId to, EdgeState state)
    {
        if (2 * (used_ + 1) > keys_.size())
            grow();
        const std::uint64_t k = key(from, to);
        const std::size_t mask = keys_.size() - 1;
        std::size_t i = detail::mix64(k) & mask;
        while (keys_[i] != EMPTY_KEY && keys_[i] != k)
            i = (i + 1) & mask;
        if (keys_[i] == EMPTY_KEY)
        {
            keys_[i] = k;
            ++used_;
        }
        states_[i] = state;
    }

    EdgeState EdgeValidity::stateEither(NodeId a, NodeId b) const
    {
        const EdgeState ab = state(a, b);
        const EdgeState ba = state(b, a);
        if (ab == EdgeState::Invalid || ba == EdgeState::Invalid)
            return EdgeState::Invalid;
        return ab == EdgeState::Valid || ba == EdgeState::Valid ? EdgeState::Valid : EdgeState::Unknown;
    }
}  // namespace ompl_mgs
