#include <ompl_mgs/search/EdgeOffers.h>

#include <algorithm>

namespace ompl_mgs
{
    namespace
    {
        constexpr std::uint32_t NO_ENTRY = ~std::uint32_t(0);
    }  // namespace

    void EdgeOffers::clear()
    {
        head_.clear();
        offers_.clear();
    }

    void EdgeOffers::offer(NodeId to, NodeId from, double g, double cost)
    {
        if (to >= head_.size())
            head_.resize(std::max<std::size_t>(std::size_t(to) + 1, head_.size() * 3 / 2 + 64), NO_ENTRY);
        offers_.push_back(Entry{from, head_[to], g, cost});
        head_[to] = static_cast<std::uint32_t>(offers_.size() - 1);
    }

    bool EdgeOffers::best(NodeId to, Offer& out, const EdgeValidity& edges, bool either) const
    {
        if (to >= head_.size())
            return false;
        bool found = false;
        for (std::uint32_t e = head_[to]; e != NO_ENTRY; e = offers_[e].next)
        {
            const Entry& entry = offers_[e];
            if (found && !(entry.g < out.g))
                continue;
            if ((either ? edges.stateEither(entry.from, to) : edges.state(entry.from, to)) ==
                EdgeState::Invalid)
                continue;
            out = Offer{entry.from, entry.g, entry.cost};
            found = true;
        }
        return found;
    }
}  // namespace ompl_mgs
