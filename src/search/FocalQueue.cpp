#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/FocalQueue.h>

#include <algorithm>
#include <cmath>

namespace ompl_mgs
{
    FocalQueue::FocalQueue(double epsilon, std::size_t orders) : epsilon_(1.0), orders_(orders)
    {
        if (orders < 1 || orders > MAX_ORDERS)
            throw InputError("FocalQueue: orders", "must be in [1, " + std::to_string(MAX_ORDERS) +
                                                       "], got " + std::to_string(orders));
        setEpsilon(epsilon);
    }

    void FocalQueue::setEpsilon(double epsilon)
    {
        if (!(epsilon >= 1.0) || !std::isfinite(epsilon))
            throw InputError("FocalQueue: epsilon",
                             "must be finite and >= 1, got " + std::to_string(epsilon));
        epsilon_ = epsilon;
        updateBound();
    }

    FocalQueue::Set::iterator FocalQueue::firstAbove(double value)
    {
        // Entries compare by (f, order): the largest order puts the probe after every entry with f == value.
        return open_.upper_bound(Entry{value, std::numeric_limits<std::uint64_t>::max(), INVALID_NODE});
    }

    void FocalQueue::addToFocal(NodeId id)
    {
        Slot& s = slots_[id];
        for (std::size_t k = 0; k < orders_; ++k)
            s.focalIts[k] = focal_[k].insert(Entry{s.focalKeys[k], s.order, id}).first;
        s.inFocal = true;
    }

    void FocalQueue::removeFromFocal(NodeId id)
    {
        Slot& s = slots_[id];
        for (std::size_t k = 0; k < orders_; ++k)
            focal_[k].erase(s.focalIts[k]);
        s.inFocal = false;
    }

    void FocalQueue::updateBound()
    {
        const double newBound =
            open_.empty() ? -std::numeric_limits<double>::infinity() : epsilon_ * open_.begin()->key;
        if (newBound > bound_)
        {
            // f_min rose: states with bound < f <= newBound enter FOCAL.
            for (auto it = firstAbove(bound_); it != open_.end() && it->key <= newBound; ++it)
                if (!slots_[it->id].inFocal)
                    addToFocal(it->id);
        }
        else if (newBound < bound_)
        {
            // f_min fell: states with newBound < f <= bound leave FOCAL.
            for (auto it = firstAbove(newBound); it != open_.end() && it->key <= bound_; ++it)
                if (slots_[it->id].inFocal)
                    removeFromFocal(it->id);
        }
        bound_ = newBound;
    }

    void FocalQueue::push(NodeId id, double f, double focalKey)
    {
        std::array<double, MAX_ORDERS> keys;
        keys.fill(focalKey);
        push(id, f, keys.data());
    }

    void FocalQueue::push(NodeId id, double f, const double* focalKeys)
    {
        if (id >= slots_.size())
            slots_.resize(std::size_t(id) + 1);
        if (slots_[id].inOpen)
            remove(id);
        Slot& s = slots_[id];
        s.f = f;
        std::copy(focalKeys, focalKeys + orders_, s.focalKeys.begin());
        s.order = nextOrder_++;
        s.openIt = open_.insert(Entry{f, s.order, id}).first;
        s.inOpen = true;
        updateBound();
        // updateBound only walks the band between the old and the new bound; the new state may lie below
        // both.
        if (!slots_[id].inFocal && f <= bound_)
            addToFocal(id);
    }

    void FocalQueue::remove(NodeId id)
    {
        if (!contains(id))
            return;
        Slot& s = slots_[id];
        if (s.inFocal)
            removeFromFocal(id);
        open_.erase(s.openIt);
        s.inOpen = false;
        updateBound();
    }

    NodeId FocalQueue::pop()
    {
        const NodeId id = focal_[turn_].begin()->id;
        remove(id);
        turn_ = (turn_ + 1) % orders_;
        return id;
    }

    void FocalQueue::clear()
    {
        open_.clear();
        for (Set& focal : focal_)
            focal.clear();
        slots_.clear();
        turn_ = 0;
        bound_ = -std::numeric_limits<double>::infinity();
        nextOrder_ = 0;
    }

    bool FocalQueue::invariantHolds() const
    {
        const double b =
            open_.empty() ? -std::numeric_limits<double>::infinity() : epsilon_ * open_.begin()->key;
        if (b != bound_)
            return false;
        std::size_t expected = 0;
        for (const Entry& e : open_)
        {
            const bool shouldBeIn = e.key <= b;
            expected += shouldBeIn ? 1 : 0;
            if (slots_[e.id].inFocal != shouldBeIn)
                return false;
        }
        for (std::size_t k = 0; k < orders_; ++k)
            if (focal_[k].size() != expected)
                return false;
        return true;
    }
}  // namespace ompl_mgs
