#pragma once
// A plain keyed OPEN list: nodes ordered by (key, insertion order), with update and removal by node id.
// Used by weighted A* (key g + w h) and by MGS connect searches (their own key). Ordered, so it can be
// walked in key order, and ties break by insertion order (deterministic).

#include <ompl_mgs/search/NodeId.h>
#include <ompl_mgs/search/detail/PoolAllocator.h>

#include <cstdint>
#include <set>
#include <vector>

namespace ompl_mgs
{
    class OpenList
    {
      public:
        struct Entry
        {
            double key;
            std::uint64_t order;
            NodeId id;
        };

        /// Inserts id with key, or moves it to key (a new insertion order) if present.
        void push(NodeId id, double key);
        bool contains(NodeId id) const { return id < slots_.size() && slots_[id].present; }
        /// The key of a present node.
        double key(NodeId id) const { return slots_[id].it->key; }
        /// Removes id if present.
        void remove(NodeId id);
        bool empty() const { return set_.empty(); }
        std::size_t size() const { return set_.size(); }
        NodeId top() const { return set_.begin()->id; }
        double topKey() const { return set_.begin()->key; }
        NodeId pop();
        void clear();

        /// Visits entries in order (key, then insertion order); f(const Entry&).
        template <class F>
        void forEach(F&& f) const
        {
            for (const Entry& e : set_)
                f(e);
        }

      private:
        struct Less
        {
            bool operator()(const Entry& a, const Entry& b) const
            {
                return a.key < b.key || (a.key == b.key && a.order < b.order);
            }
        };
        using Set = std::set<Entry, Less, PoolAllocator<Entry>>;
        struct Slot
        {
            Set::iterator it;
            bool present = false;
        };

        Set set_;
        std::vector<Slot> slots_;
        std::uint64_t nextOrder_ = 0;
    };
}  // namespace ompl_mgs
