#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/detail/FrontierIndex.h>

#include <cmath>
#include <nanoflann.hpp>

namespace ompl_mgs
{
    namespace
    {
        // nanoflann reads points through this view: tree index i is the slot order[i].
        struct EmbeddedPoints
        {
            const std::vector<double>* embedded{nullptr};
            const std::vector<FrontierIndex::Slot>* order{nullptr};
            std::size_t dimension{0};

            std::size_t kdtree_get_point_count() const { return order->size(); }
            double kdtree_get_pt(std::size_t i, std::size_t d) const
            {
                return (*embedded)[static_cast<std::size_t>((*order)[i]) * dimension + d];
            }
            template <class BoundingBox>
            bool kdtree_get_bbox(BoundingBox&) const
            {
                return false;
            }
        };

        using Tree =
            nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, EmbeddedPoints>,
                                                       EmbeddedPoints, -1, std::size_t>;

        // Rebuild once dead slots in the tree outnumber live ones (and are more than a handful).
        constexpr std::size_t MIN_DEAD_FOR_REBUILD = 64;
        constexpr std::size_t LEAF_SIZE = 16;
    }  // namespace

    struct FrontierIndex::Impl
    {
        const MgsStateMetric* metric;
        std::size_t dimension;
        std::size_t embeddedDimension;

        std::vector<double> values;    // dimension per slot
        std::vector<double> embedded;  // embeddedDimension per slot
        std::vector<Key> keys;
        std::vector<std::uint8_t> alive;
        std::vector<Slot> freeSlots;  // slots no longer referenced by the tree
        std::vector<Slot> order;      // tree index -> slot
        std::size_t live{0};
        std::size_t deadInTree{0};
        std::size_t rebuilds{0};

        EmbeddedPoints points;
        std::unique_ptr<Tree> tree;
        // Scratch for the query's embedding: queries allocate nothing (one planner, one thread).
        mutable std::vector<double> queryEmbedded;

        explicit Impl(const MgsStateMetric& m)
            : metric(&m),
              dimension(m.dimension()),
              embeddedDimension(m.embeddedDimension()),
              queryEmbedded(m.embeddedDimension())
        {
            points.embedded = &embedded;
            points.order = &order;
            points.dimension = embeddedDimension;
            resetTree();
        }

        void resetTree()
        {
            // The constructor indexes every point already listed in order.
            tree = std::make_unique<Tree>(static_cast<int>(embeddedDimension), points,
                                          nanoflann::KDTreeSingleIndexAdaptorParams(LEAF_SIZE));
        }

        void rebuild()
        {
            std::vector<Slot> kept;
            kept.reserve(live);
            for (Slot s : order)
            {
                if (alive[s])
                    kept.push_back(s);
                else
                    freeSlots.push_back(s);
            }
            order.swap(kept);
            deadInTree = 0;
            ++rebuilds;
            resetTree();
        }
    };

    namespace
    {
        // Receives candidates from the tree (embedded distance <= worstDist), ranks them by true distance.
        class ExactNearestResult
        {
          public:
            using DistanceType = double;
            using IndexType = std::size_t;

            ExactNearestResult(const FrontierIndex::Impl& impl, const double* query, double maxSquared)
                : impl_(impl), query_(query), bestSquared_(maxSquared)
            {
            }

            std::size_t size() const { return best_.found() ? 1 : 0; }
            bool full() const { return best_.found(); }

            bool addPoint(double, std::size_t treeIndex)
            {
                const FrontierIndex::Slot slot = impl_.order[treeIndex];
                if (!impl_.alive[slot])
                    return true;
                const double d = impl_.metric->squaredDistance(query_, &impl_.values[slot * impl_.dimension]);
                const FrontierIndex::Key key = impl_.keys[slot];
                if (d < bestSquared_ || (d == bestSquared_ && key < best_.key))
                {
                    bestSquared_ = d;
                    best_.key = key;
                    best_.slot = slot;
                }
                return true;
            }

            // Slightly above the best so that a candidate at an equal distance is still seen (tie-break).
            double worstDist() const
            {
                return std::nextafter(bestSquared_, std::numeric_limits<double>::infinity());
            }

            FrontierIndex::Nearest result() const
            {
                FrontierIndex::Nearest n = best_;
                if (n.found())
                    n.distance = std::sqrt(bestSquared_);
                return n;
            }

          private:
            const FrontierIndex::Impl& impl_;
            const double* query_;
            double bestSquared_;
            FrontierIndex::Nearest best_;
        };
    }  // namespace

    FrontierIndex::FrontierIndex(const MgsStateMetric& metric) : impl_(std::make_unique<Impl>(metric)) {}
    FrontierIndex::~FrontierIndex() = default;
    FrontierIndex::FrontierIndex(FrontierIndex&&) noexcept = default;
    FrontierIndex& FrontierIndex::operator=(FrontierIndex&&) noexcept = default;

    FrontierIndex::Slot FrontierIndex::insert(Key key, const double* values)
    {
        if (key == NO_KEY)
            throw InputError("FrontierIndex::insert", "key " + std::to_string(key) + " is reserved");
        Impl& m = *impl_;
        Slot slot;
        if (!m.freeSlots.empty())
        {
            slot = m.freeSlots.back();
            m.freeSlots.pop_back();
        }
        else
        {
            slot = static_cast<Slot>(m.keys.size());
            m.keys.push_back(NO_KEY);
            m.alive.push_back(0);
            m.values.resize(m.values.size() + m.dimension);
            m.embedded.resize(m.embedded.size() + m.embeddedDimension);
        }
        m.keys[slot] = key;
        m.alive[slot] = 1;
        std::copy(values, values + m.dimension, m.values.begin() + slot * m.dimension);
        m.metric->embed(values, &m.embedded[slot * m.embeddedDimension]);
        m.order.push_back(slot);
        m.tree->addPoints(m.order.size() - 1, m.order.size() - 1);
        ++m.live;
        return slot;
    }

    void FrontierIndex::remove(Slot slot)
    {
        Impl& m = *impl_;
        if (slot >= m.alive.size() || !m.alive[slot])
            throw InputError("FrontierIndex::remove", "slot " + std::to_string(slot) + " is not live");
        m.alive[slot] = 0;
        --m.live;
        ++m.deadInTree;
        if (m.deadInTree >= MIN_DEAD_FOR_REBUILD && m.deadInTree > m.live)
            m.rebuild();
    }

    void FrontierIndex::clear()
    {
        Impl& m = *impl_;
        m.values.clear();
        m.embedded.clear();
        m.keys.clear();
        m.alive.clear();
        m.freeSlots.clear();
        m.order.clear();
        m.live = 0;
        m.deadInTree = 0;
        m.resetTree();
    }

    std::size_t FrontierIndex::size() const
    {
        return impl_->live;
    }
    FrontierIndex::Key FrontierIndex::key(Slot slot) const
    {
        return impl_->keys.at(slot);
    }
    const double* FrontierIndex::values(Slot slot) const
    {
        return &impl_->values.at(slot * impl_->dimension);
    }
    std::size_t FrontierIndex::rebuilds() const
    {
        return impl_->rebuilds;
    }

    FrontierIndex::Nearest FrontierIndex::nearest(const double* query, double maxDistance,
                                                  double approximation) const
    {
        const Impl& m = *impl_;
        if (m.live == 0 || !(maxDistance >= 0.0))
            return {};
        const double maxSquared = std::isinf(maxDistance) ? maxDistance : maxDistance * maxDistance;
        ExactNearestResult result(m, query, maxSquared);
        m.metric->embed(query, m.queryEmbedded.data());
        m.tree->findNeighbors(result, m.queryEmbedded.data(),
                              nanoflann::SearchParams(32, static_cast<float>(approximation)));
        return result.result();
    }

    std::vector<FrontierIndex::Slot> FrontierIndex::liveSlots() const
    {
        std::vector<Slot> slots;
        slots.reserve(impl_->live);
        for (Slot s = 0; s < impl_->alive.size(); ++s)
            if (impl_->alive[s])
                slots.push_back(s);
        return slots;
    }

    FrontierIndex::Nearest nearestOverFrontiers(const std::vector<const FrontierIndex*>& frontiers,
                                                const double* query, double maxDistance, std::size_t& which,
                                                double approximation)
    {
        FrontierIndex::Nearest best;
        which = frontiers.size();
        double bound = maxDistance;
        for (std::size_t i = 0; i < frontiers.size(); ++i)
        {
            if (frontiers[i] == nullptr || frontiers[i]->empty())
                continue;
            const FrontierIndex::Nearest n = frontiers[i]->nearest(query, bound, approximation);
            if (!n.found())
                continue;
            if (!best.found() || n.distance < best.distance ||
                (n.distance == best.distance && n.key < best.key))
            {
                best = n;
                which = i;
                // Just above, so that an equally near state of a later frontier is still compared by key.
                bound = std::nextafter(n.distance, std::numeric_limits<double>::infinity());
            }
        }
        return best;
    }
}  // namespace ompl_mgs
