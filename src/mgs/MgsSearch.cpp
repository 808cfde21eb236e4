#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/search/LazyEdgeChecks.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        double secondsSince(Clock::time_point t0)
        {
            return std::chrono::duration<double>(Clock::now() - t0).count();
        }

        std::uint64_t bit(unsigned int graph)
        {
            return std::uint64_t(1) << graph;
        }

        constexpr unsigned int MAX_SUBGRAPHS = 64;  // closed-in masks are 64 bits wide
        /// States a merge hands on between two looks at the termination condition.
        constexpr std::size_t MERGE_CLOCK_INTERVAL = 256;

        MgsStateMetric latticeMetric(const Lattice& lattice)
        {
            std::vector<double> weights(lattice.dimension(), 1.0);
            std::vector<double> periods(lattice.dimension(), 0.0);
            for (unsigned int i = 0; i < lattice.dimension(); ++i)
                if (lattice.axis(i).angular)
                    periods[i] = 2.0 * M_PI;
            return MgsStateMetric(std::move(weights), std::move(periods));
        }
    }  // namespace

    /// A sub-graph's records seen by the shared lazy-edge checks (search/LazyEdgeChecks.h).
    struct MgsSearch::Tree
    {
        MgsSearch& search;
        SubGraph& graph;
        double g(NodeId id) const { return graph.g(id); }
        NodeId parent(NodeId id) const { return graph.parent(id); }
        void reparent(NodeId id) { search.reparent(graph, id); }
        void requeue(NodeId id) { search.enqueue(graph, id); }
    };

    MgsSearch::MgsSearch(LatticeGraph& graph, QueryHeuristics& heuristics, const MgsSettings& settings)
        : graph_(graph),
          heuristics_(heuristics),
          settings_(settings),
          metric_(latticeMetric(graph.lattice())),
          dimension_(graph.lattice().dimension())
    {
        if (!(settings_.epsilon >= 1.0) || !std::isfinite(settings_.epsilon))
            throw InputError("MGS: epsilon",
                             "must be finite and >= 1, got " + std::to_string(settings_.epsilon));
        if (settings_.maxSubgraphs < 1 || settings_.maxSubgraphs > MAX_SUBGRAPHS)
            throw InputError("MGS: max_subgraphs",
                             "must be in [1, 64], got " + std::to_string(settings_.maxSubgraphs));
        if (!(settings_.connectRadius >= 0.0))
            throw InputError("MGS: connect_radius", "must be >= 0");
        if (!graph_.lattice().hasOrigin())
            throw InputError("MGS: lattice", "the lattice origin (the start) is not set");
    }

    MgsSearch::~MgsSearch() = default;

    // ---------------------------------------------------------------- nodes

    void MgsSearch::track(NodeId id)
    {
        if (id < closedIn_.size())
            return;
        const std::size_t n = std::max<std::size_t>(graph_.nodes().size(), std::size_t(id) + 1);
        closedIn_.resize(n, 0);
        expansionCount_.resize(n, 0);
        anchorExpanded_.resize(n, 0);
        anchorEdgeCost_.resize(n, 0.0);
        nearestFrontierHint_.resize(n, INVALID_NODE);
        exactKey_.resize(n, std::numeric_limits<double>::quiet_NaN());
    }

    double MgsSearch::bookkeepingClock() const
    {
        double total = keySeconds_ + retiredFrontierSeconds_;
        for (const auto& g : graphs_)
            total += g->frontierSeconds;
        return total;
    }

    // ---------------------------------------------------------------- query set-up

    void MgsSearch::begin(const ob::Goal* goal, const std::vector<const ob::State*>& roots)
    {
        graphs_.clear();
        closedIn_.clear();
        expansionCount_.clear();
        anchorExpanded_.clear();
        anchorEdgeCost_.clear();
        nearestFrontierHint_.clear();
        exactKey_.clear();
        rootStartDistance_.clear();
        expansionLog_.clear();
        stats_ = MgsStats();
        keySeconds_ = 0.0;
        retiredFrontierSeconds_ = 0.0;
        solutionGoal_ = INVALID_NODE;
        interrupted_ = false;
        goal_ = goal;

        start_ = graph_.startNode();
        track(start_);
        graphs_.push_back(std::make_unique<SubGraph>(0, true, start_, metric_, settings_.epsilon,
                                                     heuristics_.focalCount()));
        rootStartDistance_.push_back(0.0);
        for (const ob::State* r : roots)
        {
            if (graphs_.size() >= settings_.maxSubgraphs)
                break;
            const NodeId id = graph_.nodeForState(r);
            track(id);
            if (!graph_.valid(id) || id == start_)
                continue;
            bool duplicate = false;
            for (const auto& g : graphs_)
                duplicate = duplicate || g->root() == id;
            if (duplicate)
                continue;
            pushConnectGraph(id);
        }
        stats_.subgraphs = graphs_.size();
        updateFrontierTracking();
        for (auto& g : graphs_)
        {
            g->setCost(g->root(), 0.0, INVALID_NODE);
            enqueue(*g, g->root());
        }
    }

    // ---------------------------------------------------------------- queues and relaxation

    double MgsSearch::connectKey(const SubGraph& graph, NodeId id)
    {
        const auto t0 = Clock::now();
        frontierScratch_.clear();
        for (const auto& g : graphs_)
            if (g.get() != &graph && g->active() && g->tracksFrontier())
                frontierScratch_.push_back(&g->frontier());
        // The nearest frontier state found last time for this state, or else for its parent, bounds the
        // answer from above while it is still on another frontier: the trees then prune from the first
        // level. The answer is the same as without the bound (only farther states are skipped).
        double bound = std::numeric_limits<double>::infinity();
        const NodeId parent = graph.contains(id) ? graph.parent(id) : INVALID_NODE;
        for (const NodeId from : {id, parent})
        {
            if (from == INVALID_NODE || nearestFrontierHint_[from] == INVALID_NODE)
                continue;
            const NodeId hint = nearestFrontierHint_[from];
            bool live = false;
            for (const auto& g : graphs_)
                live =
                    live || (g.get() != &graph && g->active() && g->tracksFrontier() && g->inFrontier(hint));
            if (!live)
                continue;
            bound = boundThrough(metric_.distance(graph_.nodes().values(id), graph_.nodes().values(hint)));
            break;
        }
        std::size_t which = 0;
        FrontierIndex::Nearest n = nearestOverFrontiers(frontierScratch_, graph_.nodes().values(id), bound,
                                                        which, settings_.keyApproximation);
        if (!n.found() && std::isfinite(bound))
            n = nearestOverFrontiers(frontierScratch_, graph_.nodes().values(id),
                                     std::numeric_limits<double>::infinity(), which,
                                     settings_.keyApproximation);
        nearestFrontierHint_[id] = n.found() ? NodeId(n.key) : INVALID_NODE;
        keySeconds_ += secondsSince(t0);
        exactKey_[id] = n.found() ? n.distance : std::numeric_limits<double>::infinity();
        return exactKey_[id];
    }

    void MgsSearch::enqueue(SubGraph& graph, NodeId id)
    {
        closedIn_[id] &= ~bit(graph.id());
        if (graph.isAnchor())
        {
            double keys[FocalQueue::MAX_ORDERS];
            heuristics_.focalKeys(id, keys);
            graph.open(id, graph.g(id) + heuristics_.h(id), keys, graph_.nodes().values(id));
        }
        else
            graph.open(id, lazyConnectKey(graph, id), nullptr, graph_.nodes().values(id));
    }

    double MgsSearch::lazyConnectKey(const SubGraph& graph, NodeId id)
    {
        if (!settings_.lazyConnectKeys)
            return connectKey(graph, id);
        const NodeId p = graph.parent(id);
        if (p == INVALID_NODE || std::isnan(exactKey_[p]) || !std::isfinite(exactKey_[p]))
            return connectKey(graph, id);
        // The frontier nearest to the parent is at most d(parent, id) farther from id.
        const double d = metric_.distance(graph_.nodes().values(p), graph_.nodes().values(id));
        return std::max(0.0, exactKey_[p] - d);
    }

    void MgsSearch::closeNode(SubGraph& graph, NodeId id)
    {
        graph.close(id);
        closedIn_[id] |= bit(graph.id());
    }

    void MgsSearch::relax(SubGraph& graph, NodeId from, NodeId to, double cost)
    {
        if (!graph.isAnchor())
            graph.edges().add(from, to, cost);
        const double g = graph.g(from) + cost;
        const NodeStatus status = graph.status(to);
        // A closed state only needs offers that reopen it (its own parent edge was checked).
        if (lazyIn(graph) && (status != NodeStatus::Closed ||
                              (graph.isAnchor() && settings_.reopenInAnchor && g < graph.g(to))))
            graph.offers().offer(to, from, g, cost);
        if (status == NodeStatus::Unseen)
        {
            graph.setCost(to, g, from);
        }
        else if (g < graph.g(to))
        {
            if (status == NodeStatus::Closed && !(graph.isAnchor() && settings_.reopenInAnchor))
                return;  // connect searches never reopen (their order is not by g anyway)
            const bool dropped = !std::isfinite(graph.g(to));
            graph.setCost(to, g, from);
            if (!graph.isAnchor())
            {
                // An Open connect state keeps its key (h_connect does not depend on g), unless a failed lazy
                // edge had taken it out of the queue.
                if (dropped && lazyIn(graph) && !graph.queued(to))
                    enqueue(graph, to);
                return;
            }
        }
        else
            return;
        if (graph.isAnchor())
            anchorEdgeCost_[to] = cost;
        enqueue(graph, to);
    }

    NodeId MgsSearch::popConnect(SubGraph& graph)
    {
        if (settings_.refreshConnectKeys || settings_.lazyConnectKeys)
        {
            OpenList& open = graph.open();
            for (unsigned int i = 0; i < settings_.keyRefreshBudget && !open.empty(); ++i)
            {
                const NodeId top = open.top();
                // A key query costs more than a lazy edge check: states that fail their edge never need one
                // (a failed check re-parents or drops the top, and the loop looks at the new top).
                if (lazyIn(graph) && !checkParent(graph, top))
                    continue;
                const double key = open.topKey();
                const double fresh = connectKey(graph, top);
                ++stats_.keyRefreshes;
                if (!(fresh > key))
                    break;
                // The frontier it was measured against has moved away: requeue with the true key.
                ++stats_.keysRaised;
                open.push(top, fresh);
                if (open.top() == top)
                    break;
            }
            if (open.empty())
                return INVALID_NODE;  // every state at the top failed its edge
        }
        return graph.pop();
    }

    // ---------------------------------------------------------------- expansion

    void MgsSearch::expand(SubGraph& graph, NodeId id)
    {
        closeNode(graph, id);
        ++graph.expansions;
        ++stats_.expansions;
        if (graph.isAnchor())
        {
            ++stats_.anchorExpansions;
            if (anchorExpanded_[id])
                ++stats_.anchorReopened;
            anchorExpanded_[id] = 1;
        }
        else
            ++stats_.connectExpansions;
        if (expansionCount_[id] < 255)
            ++expansionCount_[id];
        if (settings_.logExpansions)
            expansionLog_.emplace_back(id, graph.id());

        const bool lazy = lazyIn(graph);
        const bool reopen = graph.isAnchor() && settings_.reopenInAnchor;
        auto visit = [&](NodeId next, double cost, SuccessorKind kind)
        {
            track(next);
            if (kind == SuccessorKind::Primitive)
            {
                if (graph.status(next) == NodeStatus::Closed && !reopen)
                    return;  // nothing could change: no motion check spent
                if (lazy)
                {
                    // The motion is checked when next is popped (checkParent), if it ever is.
                    if (graph_.edges().stateEither(id, next) != EdgeState::Invalid)
                        relax(graph, id, next, cost);
                    return;
                }
                if (graph_.checkMotion(id, next))
                    relax(graph, id, next, cost);
                return;
            }
            // The step of an off-lattice node onto the lattice and the straight goal connections are checked
            // now.
            if (!graph_.checkMotion(id, next))
                return;
            if (lazy)
                graph_.edges().setState(id, next, EdgeState::Valid);
            relax(graph, id, next, cost);
        };
        // Expansions are not interrupted (a merge can be, see merge()): one costs milliseconds at most.
        graph_.forEachSuccessor(id, ob::plannerNonTerminatingCondition(),
                                graph.isAnchor() ? GoalConnections::OffLattice : GoalConnections::None,
                                visit);
    }

    // ---------------------------------------------------------------- connections and merges

    void MgsSearch::tryToConnect(const SubGraph& graph, NodeId id, std::vector<Connection>& out)
    {
        out.clear();
        const double* values = graph_.nodes().values(id);
        for (const auto& other : graphs_)
        {
            if (other.get() == &graph || !other->active() || !other->tracksFrontier() ||
                other->frontier().empty())
                continue;
            const FrontierIndex::Nearest n =
                other->frontier().nearest(values, settings_.connectRadius, settings_.connectApproximation);
            if (!n.found())
                continue;
            if (n.key == id)
            {
                out.push_back(Connection{other->id(), id, 0.0});  // the same state is on both frontiers
                continue;
            }
            if (graph_.invalid(n.key))
                continue;  // a frontier state found invalid since (lazy states): its own search drops it
            ++stats_.connectAttempts;
            if (graph_.checkMotion(id, n.key))
            {
                if (settings_.lazyEdges)
                    graph_.edges().setState(id, n.key, EdgeState::Valid);
                ++stats_.connections;
                out.push_back(Connection{other->id(), n.key, graph_.connectionCost(id, n.key)});
            }
        }
    }

    std::pair<SubGraph*, SubGraph*> MgsSearch::chooseMergingOrder(SubGraph& a, SubGraph& b)
    {
        // The anchor always receives; otherwise the graph whose root looks closer to the start, which is the
        // one likely to reach the anchor sooner (paper, appendix). Ties: the smaller id receives.
        if (a.isAnchor())
            return {&a, &b};
        if (b.isAnchor())
            return {&b, &a};
        const double da = rootStartDistance_[a.id()];
        const double db = rootStartDistance_[b.id()];
        if (da < db || (da == db && a.id() < b.id()))
            return {&a, &b};
        return {&b, &a};
    }

    void MgsSearch::addState(SubGraph& receiver, const SubGraph& absorbed, NodeId id, double g, NodeId parent,
                             double edgeCost)
    {
        const NodeStatus status = receiver.status(id);
        if (receiver.isAnchor())
        {
            if (settings_.lazyEdges && parent != INVALID_NODE)
            {
                // A merged edge is checked when TryToConnect or an eager connect search made it (validity
                // taken symmetric, as the merge walk itself does), else the anchor checks it when it pops id.
                // The offer is the fallback if a cheaper lazy edge fails.
                if (!settings_.lazyConnect || graph_.edges().stateEither(parent, id) == EdgeState::Valid)
                    graph_.edges().setState(parent, id, EdgeState::Valid);
                if (status != NodeStatus::Closed || (settings_.reopenInAnchor && g < receiver.g(id)))
                    receiver.offers().offer(id, parent, g, edgeCost);
            }
            // Into the anchor every state goes to OPEN (closed ones of the absorbed graph are re-expanded).
            if (status != NodeStatus::Unseen && !(g < receiver.g(id)))
                return;
            if (status == NodeStatus::Closed && !settings_.reopenInAnchor)
                return;
            receiver.setCost(id, g, parent);
            anchorEdgeCost_[id] = edgeCost;
            enqueue(receiver, id);
            return;
        }
        // Connect receiver: closed stays closed, open joins the receiver's OPEN.
        if (lazyIn(receiver) && parent != INVALID_NODE && status != NodeStatus::Closed)
            receiver.offers().offer(id, parent, g, edgeCost);
        if (status == NodeStatus::Unseen)
        {
            receiver.setCost(id, g, parent);
            if (absorbed.status(id) == NodeStatus::Closed)
                closeNode(receiver, id);
            else
                enqueue(receiver, id);
        }
        else if (status == NodeStatus::Open)
        {
            const bool dropped = !std::isfinite(receiver.g(id));
            if (g < receiver.g(id))
                receiver.setCost(id, g, parent);
            if (dropped && lazyIn(receiver) && absorbed.status(id) != NodeStatus::Closed &&
                !receiver.queued(id))
                enqueue(receiver, id);  // a failed lazy edge had taken it out of the queue
            // Expanded by the absorbed graph: its successors arrive with this merge, so expanding it again in
            // a connect search would be wasted (and break the at-most-twice bound).
            if (absorbed.status(id) == NodeStatus::Closed && receiver.queued(id))
                closeNode(receiver, id);
        }
    }

    void MgsSearch::merge(SubGraph& receiver, SubGraph& absorbed, NodeId mergePoint)
    {
        ++stats_.merges;
        // BFS from the merge point over the absorbed graph's stored edges (Algorithm 3).
        const SubGraphAdjacency adjacency(absorbed.edges(), graph_.nodes().size());
        std::vector<std::uint8_t> visited(graph_.nodes().size(), 0);
        std::vector<NodeId> queue;
        queue.reserve(absorbed.members().size());
        queue.push_back(mergePoint);
        visited[mergePoint] = 1;
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            // Every state handed on costs a key (a nearest-frontier query): look at the clock now and then.
            if (head % MERGE_CLOCK_INTERVAL == MERGE_CLOCK_INTERVAL - 1 && ptc_ != nullptr && (*ptc_)())
            {
                interrupted_ = true;
                return;
            }
            const NodeId s = queue[head];
            if (settings_.lazyEdges)
            {
                if (receiver.isAnchor())
                {
                    // Hand on only a g reached through checked edges (a failing lazy edge could raise it). A
                    // frontier state of the absorbed graph has no successors to hand on: the anchor checks it
                    // when it pops it; an expanded one is checked now.
                    const NodeId p = receiver.parent(s);
                    const bool checked = p == INVALID_NODE
                                             ? std::isfinite(receiver.g(s))
                                             : graph_.edges().stateEither(p, s) == EdgeState::Valid;
                    if (!checked && absorbed.status(s) != NodeStatus::Closed && s != mergePoint)
                        continue;
                    const std::size_t failedBefore = stats_.lazyInvalid;
                    if (!checked && !settle(receiver, s))
                    {
                        // Reached through a failing edge only: another state may still reach it validly.
                        if (stats_.lazyInvalid > failedBefore)
                            visited[s] = 0;
                        continue;
                    }
                }
                else if (!std::isfinite(receiver.g(s)))
                    continue;
            }
            const double gs = receiver.g(s);
            // With lazy connect searches, checked edges first: the walk then follows them where it can.
            const bool checkedFirst = settings_.lazyEdges && settings_.lazyConnect;
            for (int pass = checkedFirst ? 0 : 1; pass < 2; ++pass)
                for (const auto* n = adjacency.begin(s); n != adjacency.end(s); ++n)
                {
                    if (visited[n->node])
                        continue;
                    if (settings_.lazyEdges)
                    {
                        const EdgeState known = graph_.edges().stateEither(s, n->node);
                        if (known == EdgeState::Invalid || (pass == 0 && known != EdgeState::Valid))
                            continue;
                    }
                    visited[n->node] = 1;
                    addState(receiver, absorbed, n->node, gs + n->cost, s, n->cost);
                    queue.push_back(n->node);
                }
        }
        // A goal the walk could not reach (with lazy edges every stored way to it can fail once checked) would
        // be lost with the absorbed graph: the anchor reaches an off-lattice goal only from within two
        // primitives of it. Its search begins again instead (panda_shelf 60, docs/mgs.md).
        std::vector<NodeId> leftBehind;
        for (const NodeId goal : graph_.goalNodes())
            if (absorbed.contains(goal) && receiver.status(goal) == NodeStatus::Unseen)
                leftBehind.push_back(goal);
        if (!receiver.isAnchor())
            receiver.edges().append(absorbed.edges());
        for (NodeId id : absorbed.members())
            closedIn_[id] &= ~bit(absorbed.id());
        retiredFrontierSeconds_ += absorbed.frontierSeconds;
        absorbed.frontierSeconds = 0.0;
        absorbed.deactivate();
        for (const NodeId goal : leftBehind)
            if (addConnectSearch(goal))
                ++stats_.goalSearchesRestarted;
        updateFrontierTracking();
    }

    SubGraph& MgsSearch::pushConnectGraph(NodeId root)
    {
        const auto graphId = static_cast<unsigned int>(graphs_.size());
        graphs_.push_back(std::make_unique<SubGraph>(graphId, false, root, metric_, settings_.epsilon));
        rootStartDistance_.push_back(graph_.straightCost(root, start_));
        return *graphs_.back();
    }

    bool MgsSearch::addConnectSearch(NodeId root)
    {
        // Sub-graph ids are bits of closedIn_: a merged graph's id is not reused, so the ids can run out.
        if (graphs_.size() >= MAX_SUBGRAPHS)
            return false;
        SubGraph& graph = pushConnectGraph(root);
        graph.setCost(root, 0.0, INVALID_NODE);
        updateFrontierTracking();  // before its key, which is measured against the other frontiers
        enqueue(graph, root);
        return true;
    }

    void MgsSearch::updateFrontierTracking()
    {
        // Frontiers only serve the other sub-graphs: with the anchor alone they are not kept.
        const bool track = activeSubgraphs() > 1;
        for (auto& g : graphs_)
            if (g->active())
                g->setTracksFrontier(track, graph_.nodes().size() > 0 ? graph_.nodes().values(0) : nullptr,
                                     dimension_);
    }

    std::size_t MgsSearch::activeSubgraphs() const
    {
        std::size_t n = 0;
        for (const auto& g : graphs_)
            n += g->active() ? 1 : 0;
        return n;
    }

    // ---------------------------------------------------------------- main loop

    void MgsSearch::step(SubGraph& graph, NodeId id)
    {
        double b0 = bookkeepingClock();
        auto t0 = Clock::now();
        tryToConnect(graph, id, connections_);
        double spent = secondsSince(t0);
        double kept = bookkeepingClock() - b0;
        stats_.timeConnect += spent - kept;
        stats_.timeBookkeeping += kept;

        SubGraph* holder = &graph;
        for (const Connection& c : connections_)
        {
            SubGraph& other = *graphs_[c.graph];
            // Earlier merges of this step may have absorbed the target or moved its state elsewhere.
            if (!other.active() || &other == holder || !other.contains(c.node))
                continue;
            // A lazy connect search's frontier state may hang on an unchecked edge: check its way into that
            // graph first, or the merge walk would reach the graph's body through an edge that may fail.
            if (c.node != id && !other.isAnchor() && lazyIn(other) && !settle(other, c.node))
                continue;
            b0 = bookkeepingClock();
            t0 = Clock::now();
            auto [receiver, absorbed] = chooseMergingOrder(*holder, other);
            NodeId mergePoint = id;
            if (c.node != id)
            {
                // GetConnectingPath + AddVerticesAndEdges: the straight edge joins the absorbed side's end to
                // the receiver, which then walks the absorbed graph from there.
                const NodeId inReceiver = receiver == holder ? id : c.node;
                mergePoint = receiver == holder ? c.node : id;
                if (settings_.lazyEdges && receiver->isAnchor() && !settle(*receiver, inReceiver))
                    continue;  // its lazy edges failed and nothing else reaches it: no merge through it
                if (settings_.lazyEdges && !std::isfinite(receiver->g(inReceiver)))
                    continue;
                addState(*receiver, *absorbed, mergePoint, receiver->g(inReceiver) + c.cost, inReceiver,
                         c.cost);
                if (!receiver->isAnchor())
                    receiver->edges().add(inReceiver, mergePoint, c.cost);
            }
            merge(*receiver, *absorbed, mergePoint);
            if (interrupted_)
                return;
            holder = receiver;
            spent = secondsSince(t0);
            kept = bookkeepingClock() - b0;
            stats_.timeMerge += spent - kept;
            stats_.timeBookkeeping += kept;
        }
        if (holder != &graph || graph.queued(id))
            return;  // absorbed (id lives on in the receiver) or requeued by a merge with a smaller g

        t0 = Clock::now();
        const std::uint64_t elsewhere = closedIn_[id] & ~bit(graph.id());
        stats_.timeBookkeeping += secondsSince(t0);
        if (elsewhere != 0)
        {
            // Already expanded by another sub-graph: merge through this state instead of expanding it.
            b0 = bookkeepingClock();
            t0 = Clock::now();
            unsigned int k = 0;
            while ((elsewhere & bit(k)) == 0)
                ++k;
            auto [receiver, absorbed] = chooseMergingOrder(graph, *graphs_[k]);
            merge(*receiver, *absorbed, id);
            if (interrupted_)
                return;
            if (receiver == &graph && !graph.queued(id))
                closeNode(graph, id);
            spent = secondsSince(t0);
            kept = bookkeepingClock() - b0;
            stats_.timeMerge += spent - kept;
            stats_.timeBookkeeping += kept;
            return;
        }
        b0 = bookkeepingClock();
        t0 = Clock::now();
        expand(graph, id);
        spent = secondsSince(t0);
        kept = bookkeepingClock() - b0;
        stats_.timeExpand += spent - kept;
        stats_.timeBookkeeping += kept;
    }

    bool MgsSearch::goalSatisfied(NodeId id) const
    {
        if (graph_.isGoalNode(id))
            return true;
        return goal_ != nullptr && goal_->isSatisfied(graph_.nodes().state(id));
    }

    SearchOutcome MgsSearch::run(const ob::PlannerTerminationCondition& ptc)
    {
        if (solved())
            return SearchOutcome::Solved;
        if (interrupted_)
            return SearchOutcome::Timeout;
        ptc_ = &ptc;
        const SearchOutcome outcome = search(ptc);
        ptc_ = nullptr;
        return outcome;
    }

    NodeId MgsSearch::popAnchor(SubGraph& anchor)
    {
        // A goal state in FOCAL goes first. Any FOCAL state keeps the bound (f <= eps * f_min) and this one
        // ends the search; by FOCAL's order alone it can wait for seconds behind a plateau (an arm's `bfs`
        // order is flat over the goal's cell once the goal's sub-graph has merged into the anchor).
        FocalQueue& focal = anchor.focal();
        for (const NodeId goal : graph_.goalNodes())
            if (focal.inFocal(goal))
            {
                focal.remove(goal);
                return goal;
            }
        return anchor.pop();
    }

    SearchOutcome MgsSearch::search(const ob::PlannerTerminationCondition& ptc)
    {
        SubGraph& anchor = *graphs_.front();
        while (true)
        {
            if (ptc || interrupted_)
                return SearchOutcome::Timeout;
            if (anchor.queueEmpty())
                return SearchOutcome::Exhausted;
            if (settings_.maxExpansions > 0 && stats_.expansions >= settings_.maxExpansions)
                return SearchOutcome::ExpansionBudget;
            if (graph_.capReached())
                return SearchOutcome::NodeCap;

            // Phase 1: one anchor expansion (FOCAL keeps exactly {f <= eps * f_min}).
            const NodeId a = popAnchor(anchor);
            if (settings_.lazyEdges && !checkParent(anchor, a))
                continue;
            if (goalSatisfied(a))
            {
                if (settings_.lazyEdges && !verifyAnchorPath(anchor, a))
                    continue;
                anchor.close(a);
                solutionGoal_ = a;
                return SearchOutcome::Solved;
            }
            step(anchor, a);

            // Phase 2: one expansion per connect search, in id order.
            for (std::size_t i = 1; i < graphs_.size(); ++i)
            {
                SubGraph& g = *graphs_[i];
                if (!g.active() || g.queueEmpty())
                    continue;
                if (ptc || interrupted_)
                    return SearchOutcome::Timeout;
                const double b0 = bookkeepingClock();
                const auto t0 = Clock::now();
                const NodeId c = popConnect(g);
                const double spent = secondsSince(t0);
                const double kept = bookkeepingClock() - b0;
                stats_.timeExpand += spent - kept;
                stats_.timeBookkeeping += kept;
                if (c == INVALID_NODE || (lazyIn(g) && !checkParent(g, c)))
                    continue;
                step(g, c);
            }
        }
    }

    // ---------------------------------------------------------------- lazy edges (anchor)

    void MgsSearch::reparent(SubGraph& graph, NodeId id)
    {
        EdgeOffers::Offer offer;
        if (!graph_.invalid(id) && graph.offers().best(id, offer, graph_.edges(), true))
        {
            graph.setCost(id, offer.g, offer.from);
            if (graph.isAnchor())
                anchorEdgeCost_[id] = offer.cost;
            enqueue(graph, id);
            return;
        }
        // No offer left: out of the queue until an expansion or a merge reaches it again.
        graph.setCost(id, std::numeric_limits<double>::infinity(), INVALID_NODE);
        graph.dequeue(id);
    }

    bool MgsSearch::checkParent(SubGraph& graph, NodeId id)
    {
        Tree tree{*this, graph};
        return checkParentEdge(graph_, tree, id, true, stats_.lazyInvalid);
    }

    bool MgsSearch::settle(SubGraph& graph, NodeId id)
    {
        // Each failure marks one offer's edge invalid, so this ends.
        while (!checkParent(graph, id))
            if (graph.parent(id) == INVALID_NODE)
                return false;
        return true;
    }

    bool MgsSearch::verifyAnchorPath(SubGraph& anchor, NodeId goal)
    {
        Tree tree{*this, anchor};
        return verifyPath(graph_, tree, anchor.records(), goal, true, stats_.lazyInvalid);
    }

    std::vector<NodeId> MgsSearch::solutionPath() const
    {
        if (!solved())
            return {};
        return reconstructPath(graphs_.front()->records(), solutionGoal_);
    }

    double MgsSearch::solutionCost() const
    {
        double cost = 0.0;
        const std::vector<NodeId> path = solutionPath();
        for (std::size_t i = 1; i < path.size(); ++i)
            cost += anchorEdgeCost_[path[i]];
        return cost;
    }

    const MgsStats& MgsSearch::stats() const
    {
        stats_.timeKeys = keySeconds_;
        return stats_;
    }
}  // namespace ompl_mgs
