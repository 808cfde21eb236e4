#include <ompl_mgs/mgs/detail/SubGraph.h>

#include <algorithm>
#include <chrono>

namespace ompl_mgs
{
    SubGraph::SubGraph(unsigned int id, bool anchor, NodeId root, const MgsStateMetric& metric,
                       double epsilon, std::size_t focalOrders)
        : id_(id),
          anchor_(anchor),
          root_(root),
          focal_(anchor ? epsilon : 1.0, anchor ? focalOrders : 1),
          frontier_(metric)
    {
    }

    void SubGraph::ensure(NodeId id)
    {
        if (id >= records_.size())
        {
            // Grow geometrically: records are dense over the shared table, which grows one node at a time.
            const std::size_t size = std::max<std::size_t>(std::size_t(id) + 1, records_.size() * 3 / 2 + 64);
            records_.ensure(size);
            frontierSlot_.resize(size, FrontierIndex::NO_SLOT);
        }
    }

    void SubGraph::setCost(NodeId id, double g, NodeId parent)
    {
        ensure(id);
        if (records_.status(id) == NodeStatus::Unseen)
        {
            members_.push_back(id);
            // A member is Open or Closed; until open()/close() decides, count it Open without a queue entry.
            records_.setStatus(id, NodeStatus::Open);
        }
        records_.setG(id, g);
        records_.setParent(id, parent);
    }

    void SubGraph::open(NodeId id, double key, const double* focalKeys, const double* values)
    {
        ensure(id);
        records_.setStatus(id, NodeStatus::Open);
        if (anchor_)
            focal_.push(id, key, focalKeys);
        else
            open_.push(id, key);
        if (tracksFrontier_ && frontierSlot_[id] == FrontierIndex::NO_SLOT)
        {
            const auto t0 = std::chrono::steady_clock::now();
            frontierSlot_[id] = frontier_.insert(id, values);
            frontierSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
    }

    void SubGraph::close(NodeId id)
    {
        ensure(id);
        records_.setStatus(id, NodeStatus::Closed);
        if (anchor_)
            focal_.remove(id);
        else
            open_.remove(id);
        if (frontierSlot_[id] != FrontierIndex::NO_SLOT)
        {
            const auto t0 = std::chrono::steady_clock::now();
            frontier_.remove(frontierSlot_[id]);
            frontierSlot_[id] = FrontierIndex::NO_SLOT;
            frontierSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
    }

    void SubGraph::dequeue(NodeId id)
    {
        close(id);
        records_.setStatus(id, NodeStatus::Open);
    }

    void SubGraph::setTracksFrontier(bool track, const double* allValues, unsigned int dimension)
    {
        if (track == tracksFrontier_)
            return;
        tracksFrontier_ = track;
        frontier_.clear();
        std::fill(frontierSlot_.begin(), frontierSlot_.end(), FrontierIndex::NO_SLOT);
        if (!track)
            return;
        // Re-index the current OPEN states, in member order (deterministic).
        for (NodeId id : members_)
            if (records_.status(id) == NodeStatus::Open && queued(id))
                frontierSlot_[id] = frontier_.insert(id, allValues + std::size_t(id) * dimension);
    }

    void SubGraph::deactivate()
    {
        active_ = false;
        records_.clear();
        focal_.clear();
        open_.clear();
        frontier_.clear();
        frontierSlot_.clear();
        frontierSlot_.shrink_to_fit();
        edges_.clear();
        offers_.clear();
        members_.clear();
        members_.shrink_to_fit();
    }
}  // namespace ompl_mgs
