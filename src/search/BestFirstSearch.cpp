#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/LazyEdgeChecks.h>

#include <limits>

namespace ompl_mgs
{
    BestFirstSearch::BestFirstSearch(LatticeGraph& graph, SearchQueue& queue,
                                     const ompl::base::GoalRegion* region, BestFirstSettings settings)
        : graph_(graph), queue_(queue), region_(region), settings_(settings)
    {
    }

    void BestFirstSearch::begin()
    {
        records_.clear();
        offers_.clear();
        queue_.clear();
        solution_ = INVALID_NODE;
        expansions_ = 0;
        lazyInvalid_ = 0;
        expansionLog_.clear();
        const NodeId start = graph_.startNode();
        records_.ensure(graph_.nodes().size());
        records_.reach(start, 0.0, INVALID_NODE);
        push(start);
    }

    bool BestFirstSearch::isGoal(NodeId id) const
    {
        return graph_.isGoalNode(id) ||
               (region_ != nullptr && region_->isSatisfied(graph_.nodes().state(id)));
    }

    SearchOutcome BestFirstSearch::run(const ompl::base::PlannerTerminationCondition& ptc)
    {
        if (solution_ != INVALID_NODE)
            return SearchOutcome::Solved;
        while (!ptc())
        {
            if (queue_.empty())
                return SearchOutcome::Exhausted;
            if (settings_.maxExpansions > 0 && expansions_ >= settings_.maxExpansions)
                return SearchOutcome::ExpansionBudget;
            const NodeId u = queue_.pop();
            if (settings_.lazyEdges && !checkParentEdge(graph_, *this, u, false, lazyInvalid_))
                continue;
            records_.setStatus(u, NodeStatus::Closed);
            queue_.closed(u);
            if (isGoal(u))
            {
                if (settings_.lazyEdges && !verifyPath(graph_, *this, records_, u, false, lazyInvalid_))
                    continue;
                solution_ = u;
                return SearchOutcome::Solved;
            }
            if (!expand(u, ptc))
                break;
            ++expansions_;
            if (settings_.logExpansions)
                expansionLog_.push_back(u);
            if (graph_.capReached())
                return SearchOutcome::NodeCap;
        }
        return SearchOutcome::Timeout;
    }

    bool BestFirstSearch::expand(NodeId u, const ompl::base::PlannerTerminationCondition& ptc)
    {
        const double gu = records_.g(u);
        const bool lazy = settings_.lazyEdges;
        const bool reopen = settings_.reopen;
        auto relax = [&](NodeId v, double cost, SuccessorKind)
        {
            records_.ensure(std::size_t(v) + 1);
            const double g = gu + cost;
            const bool improves = g < records_.g(v);
            const bool closed = records_.status(v) == NodeStatus::Closed;
            if (lazy)
            {
                if (graph_.edges().invalid(u, v))
                    return;
                if (closed && (!reopen || !improves))
                    return;  // a closed node never needs this offer (its own parent edge was checked)
                offers_.offer(v, u, g, cost);
            }
            else if (!improves || (closed && !reopen) || !graph_.checkMotion(u, v))
                return;
            if (improves)
            {
                records_.reach(v, g, u);
                push(v);
            }
        };
        if (graph_.forEachSuccessor(u, ptc, GoalConnections::All, relax))
            return true;
        // Interrupted: u goes back to the queue so that the next run() generates its remaining edges.
        records_.setStatus(u, NodeStatus::Open);
        push(u);
        return false;
    }

    void BestFirstSearch::reparent(NodeId u)
    {
        // The best remaining offer, its edge unchecked until u is popped again; none: u waits, out of the
        // queue in effect (infinite g), until an expansion offers it again.
        EdgeOffers::Offer offer;
        records_.setStatus(u, NodeStatus::Open);
        if (!graph_.invalid(u) && offers_.best(u, offer, graph_.edges(), false))
        {
            records_.setG(u, offer.g);
            records_.setParent(u, offer.from);
            push(u);
            return;
        }
        records_.setG(u, std::numeric_limits<double>::infinity());
        records_.setParent(u, INVALID_NODE);
    }

    void BestFirstSearch::requeue(NodeId id)
    {
        records_.setStatus(id, NodeStatus::Open);
        push(id);
    }
}  // namespace ompl_mgs
