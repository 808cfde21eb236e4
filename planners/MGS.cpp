#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/roots/FixedRootSelector.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/NoRootSelector.h>
#include <ompl_mgs/mgs/FocalHeuristic.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mgs
{
    namespace
    {
        std::vector<std::vector<double>> parseRoots(const std::string& text, const std::string& where)
        {
            std::vector<std::vector<double>> roots;
            std::stringstream all(text);
            std::string rootText;
            while (std::getline(all, rootText, ';'))
            {
                if (rootText.find_first_not_of(" \t") == std::string::npos)
                    continue;
                std::vector<double> values;
                std::stringstream one(rootText);
                std::string item;
                while (std::getline(one, item, ','))
                {
                    std::size_t used = 0;
                    double v = 0.0;
                    const std::size_t first = item.find_first_not_of(" \t");
                    const std::size_t last = item.find_last_not_of(" \t");
                    const std::string trimmed =
                        first == std::string::npos ? "" : item.substr(first, last - first + 1);
                    try
                    {
                        v = std::stod(trimmed, &used);
                    }
                    catch (const std::exception&)
                    {
                        used = 0;
                    }
                    if (trimmed.empty() || used != trimmed.size() || !std::isfinite(v))
                        throw InputError(where + ": root " + std::to_string(roots.size()),
                                         "'" + trimmed + "' is not a number");
                    values.push_back(v);
                }
                roots.push_back(std::move(values));
            }
            return roots;
        }
    }  // namespace

    MGS::MGS(const ob::SpaceInformationPtr& si) : LatticePlannerBase(si, "MGS")
    {
        setReopen(true);  // the anchor's focal bound needs reopening (see MgsSettings::reopenInAnchor)
        declareParam<double>("epsilon", this, &MGS::setEpsilon, &MGS::getEpsilon, "1.:0.1:1000.");
        declareParam<unsigned int>("max_subgraphs", this, &MGS::setMaxSubgraphs, &MGS::getMaxSubgraphs,
                                   "1:1:64");
        declareParam<double>("connect_radius", this, &MGS::setConnectRadius, &MGS::getConnectRadius,
                             "-1.:0.5:1000.");
        declareParam<std::string>("root_selection", this, &MGS::setRootSelection, &MGS::getRootSelection);
        declareParam<std::string>("roots", this, &MGS::setRoots, &MGS::getRoots);
        declareParam<std::string>("focal_heuristic", this, &MGS::setFocalHeuristic, &MGS::getFocalHeuristic);
        declareParam<bool>("refresh_keys", this, &MGS::setRefreshKeys, &MGS::getRefreshKeys);
        declareParam<bool>("lazy_connect", this, &MGS::setLazyConnect, &MGS::getLazyConnect);
        declareParam<unsigned int>("key_refresh_budget", this, &MGS::setKeyRefreshBudget,
                                   &MGS::getKeyRefreshBudget, "0:1:1000");
        addPlannerProgressProperty(
            "subgraphs INTEGER", [this] { return std::to_string(search_ ? search_->activeSubgraphs() : 0); });
    }

    MGS::~MGS() = default;

    void MGS::setEpsilon(double epsilon)
    {
        if (!(epsilon >= 1.0) || !std::isfinite(epsilon))
            throw InputError(getName() + ": epsilon",
                             "must be finite and >= 1, got " + std::to_string(epsilon));
        settings_.epsilon = epsilon;
    }

    void MGS::setMaxSubgraphs(unsigned int m)
    {
        if (m < 1 || m > 64)
            throw InputError(getName() + ": max_subgraphs", "must be in [1, 64], got " + std::to_string(m));
        settings_.maxSubgraphs = m;
    }

    void MGS::setConnectRadius(double radius)
    {
        if (std::isnan(radius))
            throw InputError(getName() + ": connect_radius", "must be a number (< 0 = no radius)");
        connectRadius_ = radius;
    }

    void MGS::setFocalHeuristic(const std::string& name)
    {
        checkFocalHeuristicName(name, getName() + ": focal_heuristic");
        focalHeuristicName_ = name;
    }

    void MGS::setRootSelection(const std::string& name)
    {
        if (name == "goal" || name == "none" || name == "fixed")
            rootSelection_ = name;
        else if (customSelector_ && (name == customSelector_->name() || name == "workspace"))
            rootSelection_ = customSelector_->name();
        else
            throw InputError(getName() + ": root_selection",
                             "unknown root selection '" + name + "' (valid: goal, none, fixed" +
                                 (customSelector_ ? ", " + customSelector_->name() : std::string()) +
                                 "; 'workspace' needs setRootSelector)");
    }

    void MGS::setRootSelector(RootSelectorPtr selector)
    {
        if (!selector)
            throw InputError(getName() + ": setRootSelector", "null selector");
        customSelector_ = std::move(selector);
        rootSelection_ = customSelector_->name();
    }

    void MGS::setRoots(const std::string& roots)
    {
        fixedRoots_ = parseRoots(roots, getName() + ": roots");
        rootsText_ = roots;
        if (!fixedRoots_.empty())
            rootSelection_ = "fixed";
    }

    void MGS::setFixedRoots(std::vector<std::vector<double>> roots)
    {
        fixedRoots_ = std::move(roots);
        std::ostringstream text;
        text.precision(17);
        for (std::size_t i = 0; i < fixedRoots_.size(); ++i)
        {
            text << (i ? ";" : "");
            for (std::size_t j = 0; j < fixedRoots_[i].size(); ++j)
                text << (j ? "," : "") << fixedRoots_[i][j];
        }
        rootsText_ = text.str();
        if (!fixedRoots_.empty())
            rootSelection_ = "fixed";
    }

    void MGS::clear()
    {
        LatticePlannerBase::clear();
        search_.reset();
        admissible_.reset();
        focal_.reset();
        rule_.reset();
        rootSelectionTime_ = 0.0;
        rootsSelected_ = 0;
        published_ = false;
    }

    std::vector<ob::ScopedState<>> MGS::selectRoots(const ob::State* start,
                                                    const std::vector<const ob::State*>& goals)
    {
        RootRequest request;
        request.si = si_;
        request.start = start;
        request.goalStates = goals;
        request.goal = pdef_->getGoal().get();
        request.maxRoots = settings_.maxSubgraphs - 1;
        if (rootSelection_ == "none" || request.maxRoots == 0)
            return NoRootSelector().selectRoots(request);
        if (rootSelection_ == "goal")
            return GoalRootSelector().selectRoots(request);
        if (rootSelection_ == "fixed")
        {
            // The goal states first (bidirectional part), then the user's roots in the order given.
            std::vector<ob::ScopedState<>> roots = GoalRootSelector().selectRoots(request);
            request.maxRoots -= std::min(request.maxRoots, roots.size());
            FixedRootSelector fixed(fixedRoots_, getName() + ": roots");
            for (auto& r : fixed.selectRoots(request))
                roots.push_back(std::move(r));
            return roots;
        }
        return customSelector_->selectRoots(request);
    }

    bool MGS::startMgs(ob::PlannerStatus& status)
    {
        if (getHeuristicName() == "user")
        {
            // The base keeps the user function private; MGS cannot evaluate it (reported to the lead).
            OMPL_ERROR("%s: heuristic 'user' is not supported by MGS; use 'joint' or 'task'",
                       getName().c_str());
            status = ob::PlannerStatus::ABORT;
            return false;
        }
        const LatticeGraph& g = *graph();
        const Lattice& lattice = g.lattice();
        const NodeTable& table = g.nodes();
        const ob::State* start = table.state(startNode_);
        std::vector<const ob::State*> goals;
        for (NodeId id : g.goalNodes())
            goals.push_back(table.state(id));
        const ob::Goal* goal = pdef_->getGoal().get();
        const bool exactGoalsOnly = dynamic_cast<const ob::GoalState*>(goal) != nullptr ||
                                    dynamic_cast<const ob::GoalStates*>(goal) != nullptr;

        const double scale = g.primitives().costPerLength();
        const auto& task = g.options().taskSpace;
        if (!goals.empty())
        {
            auto joint = std::make_unique<JointDistanceHeuristic>(lattice, scale);
            for (NodeId id : g.goalNodes())
                joint->addGoal(table.values(id));
            admissible_ = std::move(joint);
        }
        else
            admissible_ =
                std::make_unique<GoalDistanceHeuristic>(dynamic_cast<const ob::GoalRegion*>(goal), scale);
        focal_.reset();
        if (task && !goals.empty() && getHeuristicName() == "task")
        {
            // The task-space heuristic as the admissible one: FOCAL orders by it too (focal_heuristic unused).
            auto taskHeuristic = std::make_unique<TaskSpaceHeuristic>(task, 1.0);
            for (const ob::State* s : goals)
                taskHeuristic->addGoal(s);
            admissible_ = std::move(taskHeuristic);
        }
        else
        {
            FocalHeuristicQuery query;
            query.lattice = &lattice;
            query.scale = scale;
            query.taskSpace = task;
            query.start = start;
            query.startValues = table.values(startNode_);
            query.goalStates = goals;
            for (NodeId id : g.goalNodes())
                query.goalValues.push_back(table.values(id));
            query.exactGoals = exactGoalsOnly;
            focal_ = makeFocalHeuristic(focalHeuristicName_, query);
        }

        rule_ = std::make_unique<AdaptivePrimitiveRule>(&lattice, g.options().adaptiveThreshold, task);
        rule_->addAnchor(start, table.values(startNode_));
        for (NodeId id : g.goalNodes())
            rule_->addAnchor(table.state(id), table.values(id));

        // Root selection depends on the problem, so it runs (and is timed) here, not in setup().
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<ob::ScopedState<>> roots = selectRoots(start, goals);
        rootSelectionTime_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::vector<const ob::State*> rootStates;
        for (const auto& r : roots)
            rootStates.push_back(r.get());

        MgsSettings settings = settings_;
        settings.reopenInAnchor = getReopen();
        settings.lazyEdges = getLazyEdges();
        settings.nodeCap = getMaxNodes();
        settings.goalConnectDistance = g.options().goalThreshold;
        settings.connectRadius = connectRadius_ < 0.0 ? std::numeric_limits<double>::infinity()
                                                      : connectRadius_ * g.primitives().longestLength();
        search_ = std::make_unique<MgsSearch>(si_, lattice, g.primitives(),
                                              g.primitives().hasShort() ? rule_.get() : nullptr, *admissible_,
                                              focal_ ? *focal_ : *admissible_, settings);
        search_->begin(start, exactGoalsOnly ? nullptr : goal, goals, rootStates);
        rootsSelected_ = search_->subgraphCount() - 1;
        published_ = false;
        return true;
    }

    void MGS::publish()
    {
        auto path = std::make_shared<og::PathGeometric>(si_);
        for (NodeId id : search_->solutionPath())
            path->append(search_->nodes().state(id));
        pdef_->addSolutionPath(path, false, 0.0, getName());
        published_ = true;
    }

    ob::PlannerStatus MGS::solve(const ob::PlannerTerminationCondition& ptc)
    {
        checkValidity();
        if (!searchStarted_ || !search_)
        {
            configure();
            ob::PlannerStatus status;
            if (!beginSearch(ptc, status))
                return status;
            if (!startMgs(status))
            {
                searchStarted_ = false;
                return status;
            }
        }
        const MgsOutcome outcome = search_->run(ptc);
        expansions_ = search_->stats().expansions;
        // Stopped inside a merge: the next solve() starts over (the same search a first call makes).
        if (search_->interrupted())
            searchStarted_ = false;
        switch (outcome)
        {
            case MgsOutcome::Solved:
                if (!published_)
                    OMPL_INFORM(
                        "%s: solution of cost %g after %zu expansions (%zu anchor), %zu merges, %zu nodes",
                        getName().c_str(), search_->solutionCost(), search_->stats().expansions,
                        search_->stats().anchorExpansions, search_->stats().merges, search_->nodes().size());
                publish();
                return ob::PlannerStatus::EXACT_SOLUTION;
            case MgsOutcome::Exhausted:
                OMPL_INFORM(
                    "%s: the anchor's OPEN is empty after %zu expansions: no solution on this lattice "
                    "within the bound (resolution, primitives)",
                    getName().c_str(), search_->stats().expansions);
#if OMPL_VERSION_VALUE >= 1006000
                return ob::PlannerStatus::INFEASIBLE;
#else
                return ob::PlannerStatus::ABORT;
#endif
            case MgsOutcome::NodeCap:
                OMPL_WARN("%s: node cap reached (max_nodes = %u); stopping without a solution",
                          getName().c_str(), getMaxNodes());
                return ob::PlannerStatus::ABORT;
            case MgsOutcome::Timeout:
                break;
        }
        return ob::PlannerStatus::TIMEOUT;
    }

    void MGS::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        const MgsStats stats = search_ ? search_->stats() : MgsStats();
        auto& p = data.properties;
        p["expansions INTEGER"] = std::to_string(stats.expansions);
        p["anchor_expansions INTEGER"] = std::to_string(stats.anchorExpansions);
        p["connect_expansions INTEGER"] = std::to_string(stats.connectExpansions);
        p["anchor_reopened INTEGER"] = std::to_string(stats.anchorReopened);
        p["merges INTEGER"] = std::to_string(stats.merges);
        p["subgraphs INTEGER"] = std::to_string(stats.subgraphs);
        p["connect_attempts INTEGER"] = std::to_string(stats.connectAttempts);
        p["connections INTEGER"] = std::to_string(stats.connections);
        p["collision_checks INTEGER"] = std::to_string(stats.collisionChecks());
        p["motion_checks INTEGER"] = std::to_string(stats.motionChecks);
        p["state_checks INTEGER"] = std::to_string(stats.stateChecks);
        p["lazy_invalid_edges INTEGER"] = std::to_string(stats.lazyInvalid);
        p["key_refreshes INTEGER"] = std::to_string(stats.keyRefreshes);
        p["keys_raised INTEGER"] = std::to_string(stats.keysRaised);
        p["nodes INTEGER"] = std::to_string(search_ ? search_->nodes().size() : 0);
        p["time_expand REAL"] = std::to_string(stats.timeExpand);
        p["time_connect REAL"] = std::to_string(stats.timeConnect);
        p["time_merge REAL"] = std::to_string(stats.timeMerge);
        p["time_bookkeeping REAL"] = std::to_string(stats.timeBookkeeping);
        p["root_selection_time REAL"] = std::to_string(rootSelectionTime_);
        p["roots_selected INTEGER"] = std::to_string(rootsSelected_);
        if (!search_)
            return;
        const NodeTable& nodes = search_->nodes();
        data.addStartVertex(ob::PlannerDataVertex(nodes.state(search_->startNode()), 0));
        // Anchor first, so that a state held by several sub-graphs carries the smallest id as its tag.
        for (std::size_t i = 0; i < search_->subgraphCount(); ++i)
        {
            const SubGraph& graph = search_->subgraph(i);
            if (!graph.active())
                continue;
            const int tag = static_cast<int>(graph.id());
            for (NodeId id : graph.members())
            {
                const ob::PlannerDataVertex vertex(nodes.state(id), tag);
                const NodeId parent = graph.parent(id);
                if (parent == INVALID_NODE)
                {
                    data.addVertex(vertex);
                    continue;
                }
                const double cost =
                    graph.isAnchor() ? search_->anchorEdgeCost(id) : graph.g(id) - graph.g(parent);
                data.addEdge(ob::PlannerDataVertex(nodes.state(parent), tag), vertex, ob::PlannerDataEdge(),
                             ob::Cost(cost));
            }
        }
        for (NodeId goal : search_->goalNodes())
            if (search_->subgraph(0).contains(goal))
                data.addGoalVertex(ob::PlannerDataVertex(nodes.state(goal), 0));
    }
}  // namespace ompl_mgs
