#pragma once
// OPEN ordered by f and FOCAL ordered by a second key, with FOCAL holding exactly
// { s in OPEN : f(s) <= epsilon * f_min } at all times. Both are ordered sets, so when f_min rises the states
// entering FOCAL are found by walking OPEN upward from the old bound, and when f_min falls (a merge inserts
// states with small f) the states leaving FOCAL are found by walking OPEN between the new and the old bound:
// both directions exact, each costing O(log n) per state that changes membership.
// Ties break by key, then insertion order (a state that is pushed again gets a new insertion order).
//
// FOCAL may be ordered several ways at once (up to MAX_ORDERS focal keys per state, e.g. the joint distance
// and the workspace BFS distance): pop() takes the best state of each order in turn. Any state of FOCAL may
// be expanded without losing the epsilon bound, so the bound holds for every order and every turn.

#include <ompl_mgs/search/NodeId.h>
#include <ompl_mgs/search/detail/PoolAllocator.h>

#include <array>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

namespace ompl_mgs
{
    class FocalQueue
    {
      public:
        static constexpr std::size_t MAX_ORDERS = 4;

        /// orders in [1, MAX_ORDERS]: focal keys per state, popped in turn.
        explicit FocalQueue(double epsilon = 1.0, std::size_t orders = 1);
        std::size_t orders() const { return orders_; }

        /// epsilon >= 1; FOCAL is rebuilt for the new bound.
        void setEpsilon(double epsilon);
        double epsilon() const { return epsilon_; }

        /// Inserts id, or moves it to the new keys if present (one focal key: every order uses it).
        void push(NodeId id, double f, double focalKey);
        /// The same with orders() focal keys.
        void push(NodeId id, double f, const double* focalKeys);
        /// Removes id if present.
        void remove(NodeId id);
        bool contains(NodeId id) const { return id < slots_.size() && slots_[id].inOpen; }
        bool inFocal(NodeId id) const { return id < slots_.size() && slots_[id].inFocal; }

        bool empty() const { return open_.empty(); }
        std::size_t size() const { return open_.size(); }
        std::size_t focalSize() const { return focal_[0].size(); }
        /// Best FOCAL state of the order whose turn it is (smallest focal key); the queue must not be empty.
        NodeId top() const { return focal_[turn_].begin()->id; }
        /// Takes top() out and passes the turn to the next order.
        NodeId pop();
        /// Smallest f in OPEN (infinity when empty) and the FOCAL bound epsilon * f_min.
        double minF() const
        {
            return open_.empty() ? std::numeric_limits<double>::infinity() : open_.begin()->key;
        }
        double bound() const { return bound_; }
        double f(NodeId id) const { return slots_[id].f; }
        double focalKey(NodeId id, std::size_t order = 0) const { return slots_[id].focalKeys[order]; }
        void clear();

        /// Visits OPEN in f order / FOCAL in the first order's focal-key order; fn(NodeId).
        template <class F>
        void forEachOpen(F&& fn) const
        {
            for (const Entry& e : open_)
                fn(e.id);
        }
        template <class F>
        void forEachFocal(F&& fn) const
        {
            for (const Entry& e : focal_[0])
                fn(e.id);
        }

        /// Checks FOCAL == { s in OPEN : f(s) <= epsilon * f_min } by brute force (tests).
        bool invariantHolds() const;

      private:
        struct Entry
        {
            double key;
            std::uint64_t order;
            NodeId id;
        };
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
            double f = 0.0;
            std::array<double, MAX_ORDERS> focalKeys{};
            std::uint64_t order = 0;
            Set::iterator openIt;
            std::array<Set::iterator, MAX_ORDERS> focalIts;
            bool inOpen = false;
            bool inFocal = false;
        };

        void addToFocal(NodeId id);
        void removeFromFocal(NodeId id);
        /// Restores the invariant after f_min (or epsilon) changed.
        void updateBound();
        /// First OPEN entry with f > value.
        Set::iterator firstAbove(double value);

        double epsilon_;
        double bound_ = -std::numeric_limits<double>::infinity();
        std::size_t orders_;
        std::size_t turn_ = 0;
        Set open_;
        std::array<Set, MAX_ORDERS> focal_;
        std::vector<Slot> slots_;
        std::uint64_t nextOrder_ = 0;
    };
}  // namespace ompl_mgs
