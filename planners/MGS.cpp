#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/roots/FixedRootSelector.h>
#include <ompl_mgs/roots/GoalRootSelector.h>
#include <ompl_mgs/roots/NoRootSelector.h>
#include <ompl_mgs/search/FocalHeuristic.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/QueryHeuristics.h>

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
        declareParam<bool>("lazy_connect_keys", this, &MGS::setLazyConnectKeys, &MGS::getLazyConnectKeys);
        declareParam<double>("key_approximation", this, &MGS::setKeyApproximation, &MGS::getKeyApproximation,
                             "0.:0.1:10.");
        declareParam<double>("connect_approximation", this, &MGS::setConnectApproximation,
                             &MGS::getConnectApproximation, "0.:0.1:10.");
        declareParam<unsigned int>("key_refresh_budget", this, &MGS::setKeyRefreshBudget,
                                   &MGS::getKeyRefreshBudget, "0:1:1000");
        addPlannerProgressProperty("expansions INTEGER",
                                   [this] { return std::to_string(expansions_.load()); });
        addPlannerProgressProperty(
            "subgraphs INTEGER", [this] { return std::to_string(search_ ? search_->activeSubgraphs() : 0); });
    }

    MGS::~MGS() = default;

    void MGS::setEpsilon(double epsilon)
    {
        settings_.epsilon = checkedWeight(epsilon, "epsilon");
    }

    void MGS::setMaxSubgraphs(unsigned int m)
    {
        if (m < 1 || m > 64)
            throw InputError(getName() + ": max_subgraphs", "must be in [1, 64], got " + std::to_string(m));
        settings_.maxSubgraphs = m;
    }

    void MGS::setKeyApproximation(double a)
    {
        if (!(a >= 0.0) || !std::isfinite(a))
            throw InputError(getName() + ": key_approximation", "must be finite and >= 0");
        settings_.keyApproximation = a;
    }

    void MGS::setConnectApproximation(double a)
    {
        if (!(a >= 0.0) || !std::isfinite(a))
            throw InputError(getName() + ": connect_approximation", "must be finite and >= 0");
        settings_.connectApproximation = a;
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

    namespace
    {
        /// Root selections MGS makes itself (selectRoots), not through an installed selector.
        bool builtInRootSelection(const std::string& name)
        {
            return name == "goal" || name == "none" || name == "fixed";
        }
    }  // namespace

    void MGS::setRootSelection(const std::string& name)
    {
        if (builtInRootSelection(name) || rootSelector(name))
        {
            rootSelection_ = name;
            return;
        }
        std::string valid = "goal, none, fixed";
        for (const auto& selector : selectors_)
            valid += ", " + selector->name();
        throw InputError(getName() + ": root_selection",
                         "unknown root selection '" + name + "' (valid: " + valid +
                             (selectors_.empty() ? "; 'retreat' and 'workspace' need a robot set-up" : "") +
                             ")");
    }

    void MGS::addRootSelector(RootSelectorPtr selector)
    {
        if (!selector)
            throw InputError(getName() + ": addRootSelector", "null selector");
        const std::string name = selector->name();
        if (builtInRootSelection(name))
            throw InputError(getName() + ": addRootSelector", "'" + name + "' is built in");
        for (auto& installed : selectors_)
            if (installed->name() == name)
            {
                installed = std::move(selector);
                return;
            }
        selectors_.push_back(std::move(selector));
    }

    void MGS::setRootSelector(RootSelectorPtr selector)
    {
        const std::string name = selector ? selector->name() : std::string();
        addRootSelector(std::move(selector));
        rootSelection_ = name;
    }

    RootSelectorPtr MGS::rootSelector(const std::string& name) const
    {
        for (const auto& selector : selectors_)
            if (selector->name() == name)
                return selector;
        return nullptr;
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
        search_.reset();
        LatticePlannerBase::clear();
        expansions_ = 0;
        rootSelectionTime_ = 0.0;
        rootsSelected_ = 0;
        published_ = false;
    }

    std::vector<ob::ScopedState<>> MGS::selectRoots(const ob::State* start,
                                                    const std::vector<const ob::State*>& goals,
                                                    const ob::PlannerTerminationCondition& ptc)
    {
        RootRequest request;
        request.si = si_;
        request.start = start;
        request.goalStates = goals;
        request.goal = pdef_->getGoal().get();
        request.maxRoots = settings_.maxSubgraphs - 1;
        request.ptc = &ptc;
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
        return rootSelector(rootSelection_)->selectRoots(request);
    }

    bool MGS::startQuery(const ob::PlannerTerminationCondition& ptc, ob::PlannerStatus& status)
    {
        search_.reset();
        // Every root selection but "none" starts with the goal states (a search from the goal) when m > 1.
        const bool goalSearch = rootSelection_ != "none" && settings_.maxSubgraphs > 1;
        if (!beginQuery(ptc, focalHeuristicName_, status, {}, goalSearch))
            return false;
        const LatticeGraph& g = *graph();
        const ob::State* start = g.nodes().state(g.startNode());
        std::vector<const ob::State*> goals;
        for (NodeId id : g.goalNodes())
            goals.push_back(g.nodes().state(id));

        // Root selection depends on the problem, so it runs (and is timed) here, not in setup().
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<ob::ScopedState<>> roots = selectRoots(start, goals, ptc);
        rootSelectionTime_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::vector<const ob::State*> rootStates;
        for (const auto& r : roots)
            rootStates.push_back(r.get());

        MgsSettings settings = settings_;
        settings.reopenInAnchor = getReopen();
        settings.lazyEdges = getLazyEdges();
        settings.maxExpansions = getMaxExpansions();
        settings.connectRadius = connectRadius_ < 0.0 ? std::numeric_limits<double>::infinity()
                                                      : connectRadius_ * g.primitives().longestLength();
        search_ = std::make_unique<MgsSearch>(mutableGraph(), heuristics(), settings);
        search_->begin(searchGoalRegion(), rootStates);
        rootsSelected_ = search_->subgraphCount() - 1;
        published_ = false;
        return true;
    }

    void MGS::publish()
    {
        publishPath(search_->solutionPath());
        published_ = true;
    }

    ob::PlannerStatus MGS::solve(const ob::PlannerTerminationCondition& ptc)
    {
        checkValidity();
        if (!queryStarted() || !search_)
        {
            ob::PlannerStatus status;
            if (!startQuery(ptc, status))
                return status;
        }
        const SearchOutcome outcome = search_->run(ptc);
        expansions_ = search_->stats().expansions;
        // Stopped inside a merge: the next solve() starts over (the same search a first call makes).
        if (search_->interrupted())
            endQuery();
        if (outcome != SearchOutcome::Solved)
            return unsolvedStatus(outcome, search_->stats().expansions);
        if (!published_)
            OMPL_INFORM("%s: solution of cost %g after %zu expansions (%zu anchor), %zu merges, %zu nodes",
                        getName().c_str(), search_->solutionCost(), search_->stats().expansions,
                        search_->stats().anchorExpansions, search_->stats().merges, search_->nodes().size());
        publish();
        return ob::PlannerStatus::EXACT_SOLUTION;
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
        p["goal_searches_restarted INTEGER"] = std::to_string(stats.goalSearchesRestarted);
        p["connect_attempts INTEGER"] = std::to_string(stats.connectAttempts);
        p["connections INTEGER"] = std::to_string(stats.connections);
        p["lazy_invalid_edges INTEGER"] = std::to_string(stats.lazyInvalid);
        p["key_refreshes INTEGER"] = std::to_string(stats.keyRefreshes);
        p["keys_raised INTEGER"] = std::to_string(stats.keysRaised);
        addGraphProperties(data);
        p["time_expand REAL"] = std::to_string(stats.timeExpand);
        p["time_connect REAL"] = std::to_string(stats.timeConnect);
        p["time_merge REAL"] = std::to_string(stats.timeMerge);
        p["time_bookkeeping REAL"] = std::to_string(stats.timeBookkeeping);
        p["time_keys REAL"] = std::to_string(stats.timeKeys);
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
