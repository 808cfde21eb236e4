#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/LatticePlannerBase.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mgs
{
    namespace
    {
        std::vector<double> parseResolution(const std::string& text, const std::string& where)
        {
            std::vector<double> values;
            std::stringstream ss(text);
            std::string item;
            while (std::getline(ss, item, ','))
            {
                item.erase(
                    std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }),
                    item.end());
                if (item.empty())
                {
                    if (text.find_first_not_of(" \t") == std::string::npos)
                        continue;
                    throw InputError(where, "empty value in '" + text + "'");
                }
                std::size_t used = 0;
                double v = 0.0;
                try
                {
                    v = std::stod(item, &used);
                }
                catch (const std::exception&)
                {
                    used = 0;
                }
                if (used != item.size() || !(v > 0.0) || !std::isfinite(v))
                    throw InputError(where, "'" + item + "' is not a positive number");
                values.push_back(v);
            }
            return values;
        }

        std::string lowerCase(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return s;
        }
    }  // namespace

    LatticePlannerBase::LatticePlannerBase(const ob::SpaceInformationPtr& si, const std::string& name)
        : ob::Planner(si, name)
    {
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        declareParam<std::string>("resolution", this, &LatticePlannerBase::setResolution,
                                  &LatticePlannerBase::getResolution);
        declareParam<int>("long_steps", this, &LatticePlannerBase::setLongSteps,
                          &LatticePlannerBase::getLongSteps, "1:1:1000");
        declareParam<int>("short_steps", this, &LatticePlannerBase::setShortSteps,
                          &LatticePlannerBase::getShortSteps, "0:1:1000");
        declareParam<double>("adaptive_threshold", this, &LatticePlannerBase::setAdaptiveThreshold,
                             &LatticePlannerBase::getAdaptiveThreshold, "-1.:0.01:100.");
        declareParam<std::string>("edge_cost", this, &LatticePlannerBase::setEdgeCost,
                                  &LatticePlannerBase::getEdgeCost);
        declareParam<unsigned int>("max_nodes", this, &LatticePlannerBase::setMaxNodes,
                                   &LatticePlannerBase::getMaxNodes, "1:1:1000000000");
        declareParam<double>("goal_threshold", this, &LatticePlannerBase::setGoalThreshold,
                             &LatticePlannerBase::getGoalThreshold, "-1.:0.01:100.");
        declareParam<std::string>("heuristic", this, &LatticePlannerBase::setHeuristicName,
                                  &LatticePlannerBase::getHeuristicName);
        declareParam<bool>("reopen", this, &LatticePlannerBase::setReopen, &LatticePlannerBase::getReopen);
        declareParam<bool>("lazy_edges", this, &LatticePlannerBase::setLazyEdges,
                           &LatticePlannerBase::getLazyEdges);
        addPlannerProgressProperty("expansions INTEGER",
                                   [this] { return std::to_string(expansions_.load()); });
    }

    LatticePlannerBase::~LatticePlannerBase() = default;

    void LatticePlannerBase::invalidate()
    {
        configured_ = false;
    }

    void LatticePlannerBase::setResolution(const std::string& resolution)
    {
        parseResolution(resolution, getName() + ": resolution");  // reject bad text now, not at solve()
        resolution_ = resolution;
        invalidate();
    }

    void LatticePlannerBase::setLongSteps(int steps)
    {
        if (steps < 1)
            throw InputError(getName() + ": long_steps", "must be >= 1, got " + std::to_string(steps));
        longSteps_ = steps;
        invalidate();
    }

    void LatticePlannerBase::setShortSteps(int steps)
    {
        if (steps < 0)
            throw InputError(getName() + ": short_steps", "must be >= 0, got " + std::to_string(steps));
        shortSteps_ = steps;
        invalidate();
    }

    void LatticePlannerBase::setAdaptiveThreshold(double threshold)
    {
        if (!std::isfinite(threshold))
            throw InputError(getName() + ": adaptive_threshold", "must be finite");
        adaptiveThreshold_ = threshold;
        invalidate();
    }

    void LatticePlannerBase::setEdgeCost(const std::string& kind)
    {
        edgeCost_ = parseEdgeCostKind(kind, getName() + ": edge_cost");
        invalidate();
    }

    void LatticePlannerBase::setMaxNodes(unsigned int maxNodes)
    {
        if (maxNodes < 1)
            throw InputError(getName() + ": max_nodes", "must be >= 1");
        maxNodes_ = maxNodes;
        invalidate();
    }

    void LatticePlannerBase::setGoalThreshold(double threshold)
    {
        if (!std::isfinite(threshold))
            throw InputError(getName() + ": goal_threshold", "must be finite");
        goalThreshold_ = threshold;
        invalidate();
    }

    void LatticePlannerBase::setHeuristicName(const std::string& name)
    {
        const std::string lower = lowerCase(name);
        if (lower != "joint" && lower != "task" && lower != "user")
            throw InputError(getName() + ": heuristic",
                             "unknown heuristic '" + name + "' (valid: joint, task, user)");
        heuristicName_ = lower;
        invalidate();
    }

    void LatticePlannerBase::setReopen(bool reopen)
    {
        reopen_ = reopen;
        invalidate();
    }

    void LatticePlannerBase::setLazyEdges(bool lazy)
    {
        lazyEdges_ = lazy;
        invalidate();
    }

    void LatticePlannerBase::setPrimitives(std::vector<MotionPrimitive> primitives)
    {
        userPrimitives_ = std::move(primitives);
        invalidate();
    }

    void LatticePlannerBase::setTaskSpaceProvider(std::shared_ptr<const TaskSpaceProvider> provider)
    {
        taskSpace_ = std::move(provider);
        invalidate();
    }

    void LatticePlannerBase::setHeuristic(std::function<double(const ob::State*)> heuristic)
    {
        userHeuristic_ = std::move(heuristic);
        heuristicName_ = userHeuristic_ ? "user" : "joint";
        invalidate();
    }

    void LatticePlannerBase::setup()
    {
        ob::Planner::setup();
        configure();
    }

    void LatticePlannerBase::configure()
    {
        if (!si_->isSetup())
            si_->setup();
        auto lattice = std::make_shared<Lattice>(si_);
        lattice->setSteps(parseResolution(resolution_, getName() + ": resolution"),
                          getName() + ": resolution");
        const std::vector<MotionPrimitive> primitives =
            userPrimitives_.empty() ? lattice->singleJointPrimitives(longSteps_, shortSteps_)
                                    : userPrimitives_;
        PrimitiveSet set(*lattice, primitives, edgeCost_, getName() + ": primitives");
        if (heuristicName_ == "task" && !taskSpace_)
            throw InputError(getName() + ": heuristic",
                             "'task' needs a TaskSpaceProvider (setTaskSpaceProvider)");
        if (heuristicName_ == "user" && !userHeuristic_)
            throw InputError(getName() + ": heuristic", "'user' needs a heuristic function (setHeuristic)");

        LatticeGraphOptions options;
        options.taskSpace = taskSpace_;
        // Defaults: the paper's 0.1 m in task space; in joint space three long primitives.
        options.adaptiveThreshold =
            adaptiveThreshold_ >= 0.0 ? adaptiveThreshold_ : (taskSpace_ ? 0.1 : 3.0 * set.longestLength());
        options.goalThreshold = goalThreshold_ >= 0.0 ? goalThreshold_ : 2.0 * set.longestLength();
        options.maxNodes = maxNodes_;
        graph_ = std::make_unique<LatticeGraph>(std::move(lattice), std::move(set), std::move(options));
        records_.clear();
        clearOpen();
        lazy_.clear();
        lazyInvalid_ = 0;
        searchStarted_ = false;
        solutionNode_ = INVALID_NODE;
        expansions_ = 0;
        configured_ = true;
    }

    void LatticePlannerBase::clear()
    {
        ob::Planner::clear();
        records_.clear();
        clearOpen();
        lazy_.clear();
        lazyInvalid_ = 0;
        hCache_.clear();
        focalCache_.clear();
        heuristic_.reset();
        focalHeuristic_.reset();
        searchStarted_ = false;
        solutionNode_ = INVALID_NODE;
        startNode_ = INVALID_NODE;
        expansions_ = 0;
        if (graph_)
        {
            // A fresh graph frees every node and resets the counters; the lattice settings stay.
            configured_ = false;
            configure();
        }
    }

    bool LatticePlannerBase::beginSearch(const ob::PlannerTerminationCondition& ptc,
                                         ob::PlannerStatus& status)
    {
        pis_.restart();
        searchProblem_ = pdef_;
        const ob::State* start = pis_.nextStart();
        if (start == nullptr)
        {
            OMPL_ERROR("%s: no valid start state", getName().c_str());
            status = ob::PlannerStatus::INVALID_START;
            return false;
        }
        startNode_ = graph_->reset(start);
        records_.clear();
        clearOpen();
        lazy_.clear();
        lazyInvalid_ = 0;
        hCache_.clear();
        focalCache_.clear();
        expansions_ = 0;
        solutionNode_ = INVALID_NODE;

        ob::Goal* goal = pdef_->getGoal().get();
        goalRegion_ = dynamic_cast<const ob::GoalRegion*>(goal);
        if (goalRegion_ == nullptr)
        {
            OMPL_ERROR("%s: the goal must be a GoalRegion (isSatisfied with a distance)", getName().c_str());
            status = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            return false;
        }
        // GoalState(s) are reached exactly; other regions also end the search on any satisfying state.
        exactGoalsOnly_ = dynamic_cast<const ob::GoalState*>(goal) != nullptr ||
                          dynamic_cast<const ob::GoalStates*>(goal) != nullptr;
        if (goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            while (pis_.haveMoreGoalStates())
            {
                const ob::State* g = pis_.nextGoal();
                if (g != nullptr)
                    graph_->addGoal(g);
            }
            if (graph_->goalNodes().empty() && goal->hasType(ob::GOAL_LAZY_SAMPLES))
            {
                // Lazy samplers (IK) may need time: block until one goal or ptc.
                const ob::State* g = pis_.nextGoal(ptc);
                if (g != nullptr)
                    graph_->addGoal(g);
            }
        }
        if (graph_->goalNodes().empty() && exactGoalsOnly_)
        {
            OMPL_ERROR("%s: no valid goal state", getName().c_str());
            status = ob::PlannerStatus::INVALID_GOAL;
            return false;
        }

        const double scale = graph_->primitives().costPerLength();
        std::unique_ptr<Heuristic> joint;
        if (!graph_->goalNodes().empty())
        {
            auto h = std::make_unique<JointDistanceHeuristic>(graph_->lattice(), scale);
            for (NodeId g : graph_->goalNodes())
                h->addGoal(graph_->nodes().values(g));
            joint = std::move(h);
        }
        else
            joint = std::make_unique<GoalDistanceHeuristic>(goalRegion_, scale);
        std::unique_ptr<Heuristic> task;
        if (taskSpace_ && !graph_->goalNodes().empty())
        {
            auto h = std::make_unique<TaskSpaceHeuristic>(taskSpace_, 1.0);
            for (NodeId g : graph_->goalNodes())
                h->addGoal(graph_->nodes().state(g));
            task = std::move(h);
        }
        if (heuristicName_ == "user")
            heuristic_ = std::make_unique<FunctionHeuristic>(userHeuristic_);
        else if (heuristicName_ == "task" && task)
        {
            heuristic_ = std::move(task);
            task.reset();
        }
        else
            heuristic_ = std::move(joint);
        focalHeuristic_ = std::move(task);  // null: the focal key falls back to the heuristic

        records_.ensure(graph_->nodes().size());
        records_.reach(startNode_, 0.0, INVALID_NODE);
        pushOpen(startNode_);
        searchStarted_ = true;
        return true;
    }

    double LatticePlannerBase::heuristic(NodeId id)
    {
        if (id >= hCache_.size())
            hCache_.resize(std::max<std::size_t>(graph_->nodes().size(), std::size_t(id) + 1),
                           std::numeric_limits<double>::quiet_NaN());
        double& h = hCache_[id];
        if (std::isnan(h))
            h = heuristic_->estimate(graph_->nodes().state(id), graph_->nodes().values(id));
        return h;
    }

    double LatticePlannerBase::focalHeuristic(NodeId id)
    {
        if (!focalHeuristic_)
            return heuristic(id);
        if (id >= focalCache_.size())
            focalCache_.resize(std::max<std::size_t>(graph_->nodes().size(), std::size_t(id) + 1),
                               std::numeric_limits<double>::quiet_NaN());
        double& h = focalCache_[id];
        if (std::isnan(h))
            h = focalHeuristic_->estimate(graph_->nodes().state(id), graph_->nodes().values(id));
        return h;
    }

    bool LatticePlannerBase::isGoal(NodeId id) const
    {
        if (graph_->isGoalNode(id))
            return true;
        return !exactGoalsOnly_ && goalRegion_->isSatisfied(graph_->nodes().state(id));
    }

    void LatticePlannerBase::publishSolution(NodeId id)
    {
        auto path = std::make_shared<og::PathGeometric>(si_);
        for (NodeId n : reconstructPath(records_, id))
            path->append(graph_->nodes().state(n));
        pdef_->addSolutionPath(path, false, 0.0, getName());
    }

    ob::PlannerStatus LatticePlannerBase::solve(const ob::PlannerTerminationCondition& ptc)
    {
        checkValidity();
        if (!configured_ || !graph_)
            configure();
        if (searchStarted_ && searchProblem_ != pdef_)
            searchStarted_ = false;
        if (!searchStarted_)
        {
            ob::PlannerStatus status;
            if (!beginSearch(ptc, status))
                return status;
        }
        if (solutionNode_ != INVALID_NODE)
        {
            publishSolution(solutionNode_);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }

        while (!ptc())
        {
            if (openEmpty())
            {
                OMPL_INFORM(
                    "%s: the lattice is exhausted after %llu expansions: no solution exists on this "
                    "lattice (resolution, primitives)",
                    getName().c_str(), static_cast<unsigned long long>(expansions_.load()));
#if OMPL_VERSION_VALUE >= 1006000
                return ob::PlannerStatus::INFEASIBLE;
#else
                return ob::PlannerStatus::ABORT;
#endif
            }
            const NodeId u = popBest();
            if (lazyEdges_ && !checkParentEdge(u))
                continue;
            records_.setStatus(u, NodeStatus::Closed);
            if (isGoal(u))
            {
                if (lazyEdges_ && !verifyPath(u))
                    continue;
                solutionNode_ = u;
                OMPL_INFORM("%s: solution of cost %g after %llu expansions, %zu nodes", getName().c_str(),
                            records_.g(u), static_cast<unsigned long long>(expansions_.load()),
                            graph_->nodes().size());
                publishSolution(u);
                return ob::PlannerStatus::EXACT_SOLUTION;
            }
            bool interrupted = false;
            if (lazyEdges_)
                expandLazy(u, ptc, interrupted);
            else
            {
                const double gu = records_.g(u);
                const bool reopen = reopen_;
                auto wants = [&](NodeId v, double cost)
                {
                    if (v == INVALID_NODE)
                        return true;
                    if (!(gu + cost < records_.g(v)))
                        return false;
                    return reopen || records_.status(v) != NodeStatus::Closed;
                };
                auto take = [&](NodeId v, double cost)
                {
                    records_.ensure(std::size_t(v) + 1);
                    records_.reach(v, gu + cost, u);
                    pushOpen(v);
                };
                if (!graph_->expand(u, ptc, wants, take))
                {
                    // Interrupted: u goes back to OPEN so the next solve() generates its remaining edges.
                    records_.setStatus(u, NodeStatus::Open);
                    pushOpen(u);
                    interrupted = true;
                }
            }
            if (interrupted)
                break;
            ++expansions_;
            if (graph_->capReached())
            {
                OMPL_WARN("%s: node cap reached (max_nodes = %u); stopping without a solution",
                          getName().c_str(), maxNodes_);
                return ob::PlannerStatus::ABORT;
            }
        }
        return ob::PlannerStatus::TIMEOUT;
    }

    bool LatticePlannerBase::checkParentEdge(NodeId u)
    {
        // A node dropped by a failed edge (no other offer) may still sit in OPEN with an infinite key.
        if (!std::isfinite(records_.g(u)))
            return false;
        const NodeId p = records_.parent(u);
        if (p == INVALID_NODE || lazy_.valid(p, u))
            return true;
        if (graph_->checkMotion(graph_->nodes().state(p), graph_->nodes().state(u)))
        {
            lazy_.setState(p, u, EdgeState::Valid);
            return true;
        }
        lazy_.setState(p, u, EdgeState::Invalid);
        ++lazyInvalid_;
        reparent(u);
        return false;
    }

    void LatticePlannerBase::reparent(NodeId u)
    {
        // The best remaining offer, its edge unchecked until u is popped again; none: u waits, out of OPEN in
        // effect (infinite g), until an expansion offers it again.
        LazyEdges::Offer offer;
        records_.setStatus(u, NodeStatus::Open);
        if (lazy_.best(u, offer))
        {
            records_.setG(u, offer.g);
            records_.setParent(u, offer.from);
            pushOpen(u);
            return;
        }
        records_.setG(u, std::numeric_limits<double>::infinity());
        records_.setParent(u, INVALID_NODE);
    }

    bool LatticePlannerBase::verifyPath(NodeId goal)
    {
        const std::vector<NodeId> path = reconstructPath(records_, goal);
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const NodeId a = path[i - 1];
            const NodeId b = path[i];
            if (lazy_.valid(a, b))
                continue;
            if (graph_->checkMotion(graph_->nodes().state(a), graph_->nodes().state(b)))
            {
                lazy_.setState(a, b, EdgeState::Valid);
                continue;
            }
            lazy_.setState(a, b, EdgeState::Invalid);
            ++lazyInvalid_;
            reparent(b);
            if (b != goal)
            {
                records_.setStatus(goal, NodeStatus::Open);
                pushOpen(goal);
            }
            return false;
        }
        return true;
    }

    void LatticePlannerBase::expandLazy(NodeId u, const ob::PlannerTerminationCondition& ptc,
                                        bool& interrupted)
    {
        const double gu = records_.g(u);
        const bool reopen = reopen_;
        auto offer = [&](NodeId v, double cost)
        {
            if (lazy_.invalid(u, v))
                return;
            records_.ensure(std::size_t(v) + 1);
            const NodeStatus status = records_.status(v);
            const double g = gu + cost;
            const bool improves = g < records_.g(v);
            if (status == NodeStatus::Closed && (!reopen || !improves))
                return;  // a closed node never needs this offer (its own parent edge was checked)
            lazy_.offer(v, u, g, cost);
            if (improves)
            {
                records_.reach(v, g, u);
                pushOpen(v);
            }
        };
        interrupted = !graph_->expandLazy(u, ptc, offer);
        if (interrupted)
        {
            // u goes back to OPEN so that the next solve() generates its remaining edges.
            records_.setStatus(u, NodeStatus::Open);
            pushOpen(u);
        }
    }

    void LatticePlannerBase::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["expansions INTEGER"] = std::to_string(expansions_.load());
        data.properties["generated INTEGER"] = std::to_string(generated());
        data.properties["collision_checks INTEGER"] = std::to_string(motionChecks());
        data.properties["motion_checks INTEGER"] = std::to_string(motionChecks());
        data.properties["state_checks INTEGER"] = std::to_string(graph_ ? graph_->stateChecks() : 0);
        data.properties["lazy_invalid_edges INTEGER"] = std::to_string(lazyInvalid_);
        data.properties["nodes INTEGER"] = std::to_string(graph_ ? graph_->nodes().size() : 0);
        if (!graph_ || !searchStarted_)
            return;
        const NodeTable& nodes = graph_->nodes();
        data.addStartVertex(ob::PlannerDataVertex(nodes.state(startNode_)));
        for (NodeId g : graph_->goalNodes())
            if (records_.status(g) != NodeStatus::Unseen)
                data.addGoalVertex(ob::PlannerDataVertex(nodes.state(g)));
        for (NodeId id = 0; id < records_.size(); ++id)
        {
            if (records_.status(id) == NodeStatus::Unseen)
                continue;
            const NodeId p = records_.parent(id);
            if (p == INVALID_NODE)
                data.addVertex(ob::PlannerDataVertex(nodes.state(id)));
            else
                data.addEdge(ob::PlannerDataVertex(nodes.state(p)), ob::PlannerDataVertex(nodes.state(id)),
                             ob::PlannerDataEdge(), ob::Cost(records_.g(id) - records_.g(p)));
        }
    }
}  // namespace ompl_mgs
