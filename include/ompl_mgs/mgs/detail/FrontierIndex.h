#pragma once
// The frontier (OPEN states) of one MGS sub-graph as a dynamic KD-tree over continuous states, so that
// "nearest frontier state of another sub-graph" (TryToConnect, h_connect) costs a tree query instead of a
// scan over every state of every graph (the cost that made the authors' prototype slow down with m).
//
// Exactness: the tree (nanoflann, logarithmic dynamic index) holds the embedding of MgsStateMetric, whose
// distances never exceed the true ones; candidates are ranked by their true distance and the search prunes
// with the best true distance so far, so the answer is the exact nearest under the true (wrapping) metric.
// Ties go to the smaller key, so the answer depends on the set of states only, never on tree layout.
//
// Removal marks a slot dead; the tree is rebuilt from the live slots once dead ones outnumber them, which
// keeps queries proportional to the live frontier and the work per update amortised O(log^2 n).

#include <ompl_mgs/mgs/detail/MgsStateMetric.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace ompl_mgs
{
    class FrontierIndex
    {
      public:
        using Key = std::uint32_t;
        using Slot = std::uint32_t;
        static constexpr Key NO_KEY = std::numeric_limits<Key>::max();
        static constexpr Slot NO_SLOT = std::numeric_limits<Slot>::max();

        struct Nearest
        {
            Key key{NO_KEY};
            Slot slot{NO_SLOT};
            double distance{std::numeric_limits<double>::infinity()};
            bool found() const { return key != NO_KEY; }
        };

        /// The metric must outlive the index.
        explicit FrontierIndex(const MgsStateMetric& metric);
        ~FrontierIndex();
        FrontierIndex(FrontierIndex&&) noexcept;
        FrontierIndex& operator=(FrontierIndex&&) noexcept;
        FrontierIndex(const FrontierIndex&) = delete;
        FrontierIndex& operator=(const FrontierIndex&) = delete;

        /// Adds a state (metric.dimension() values); the slot stays valid until remove(slot) or clear().
        Slot insert(Key key, const double* values);
        void remove(Slot slot);
        void clear();

        std::size_t size() const;
        bool empty() const { return size() == 0; }
        Key key(Slot slot) const;
        const double* values(Slot slot) const;

        /// The live state nearest to query within maxDistance (inclusive); not found() when there is none.
        /// approximation > 0 allows an answer up to (1 + approximation) times the nearest distance (the tree
        /// prunes more; still deterministic, the same set and history give the same answer).
        Nearest nearest(const double* query, double maxDistance = std::numeric_limits<double>::infinity(),
                        double approximation = 0.0) const;

        /// Live slots in ascending slot order (deterministic), for moving a frontier into another graph.
        std::vector<Slot> liveSlots() const;

        /// Counters for tests and measurements.
        std::size_t rebuilds() const;

        struct Impl;  // defined in the source file only

      private:
        std::unique_ptr<Impl> impl_;
    };

    /// A maxDistance for nearest() that surely keeps a state at `distance` (an upper bound on the answer,
    /// e.g. a known live state) in range: the tree compares squared distances, which need not round as the
    /// root does.
    inline double boundThrough(double distance)
    {
        return distance * (1.0 + 1e-9) + 1e-12;
    }

    /// Nearest live state over several frontiers (each may be null, then skipped); ties to the smaller key,
    /// then to the earlier frontier. Returns the position of the frontier that holds it in which.
    FrontierIndex::Nearest nearestOverFrontiers(const std::vector<const FrontierIndex*>& frontiers,
                                                const double* query, double maxDistance, std::size_t& which,
                                                double approximation = 0.0);
}  // namespace ompl_mgs
