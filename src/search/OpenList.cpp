#include <ompl_mgs/search/OpenList.h>

namespace ompl_mgs
{
    void OpenList::push(NodeId id, double key)
    {
        if (id >= slots_.size())
            slots_.resize(std::size_t(id) + 1);
        Slot& s = slots_[id];
        if (s.present)
            set_.erase(s.it);
        s.it = set_.insert(Entry{key, nextOrder_++, id}).first;
        s.present = true;
    }

    void OpenList::remove(NodeId id)
    {
        if (!contains(id))
            return;
        set_.erase(slots_[id].it);
        slots_[id].present = false;
    }

    NodeId OpenList::pop()
    {
        const NodeId id = set_.begin()->id;
        set_.erase(set_.begin());
        slots_[id].present = false;
        return id;
    }

    void OpenList::clear()
    {
        set_.clear();
        slots_.clear();
        nextOrder_ = 0;
    }
}  // namespace ompl_mgs
