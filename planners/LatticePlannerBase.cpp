#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/LatticePlannerBase.h>
#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/QueryHeuristics.h>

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
        declareParam<unsigned int>("max_expansions", this, &LatticePlannerBase::setMaxExpansions,
                                   &LatticePlannerBase::getMaxExpansions, "0:1:1000000000");
        declareParam<double>("goal_threshold", this, &LatticePlannerBase::setGoalThreshold,
                             &LatticePlannerBase::getGoalThreshold, "-1.:0.01:100.");
        declareParam<double>("snap_distance", this, &LatticePlannerBase::setSnapDistance,
                             &LatticePlannerBase::getSnapDistance, "0.:0.01:10.");
        declareParam<std::string>("heuristic", this, &LatticePlannerBase::setHeuristicName,
                                  &LatticePlannerBase::getHeuristicName);
        declareParam<bool>("reopen", this, &LatticePlannerBase::setReopen, &LatticePlannerBase::getReopen);
        declareParam<bool>("lazy_edges", this, &LatticePlannerBase::setLazyEdges,
                           &LatticePlannerBase::getLazyEdges);
        declareParam<bool>("lazy_states", this, &LatticePlannerBase::setLazyStates,
                           &LatticePlannerBase::getLazyStates);
    }

    LatticePlannerBase::~LatticePlannerBase() = default;

    double LatticePlannerBase::checkedWeight(double value, const std::string& parameter) const
    {
        if (!(value >= 1.0) || !std::isfinite(value))
            throw InputError(getName() + ": " + parameter,
                             "must be finite and >= 1, got " + std::to_string(value));
        return value;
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

    void LatticePlannerBase::setMaxExpansions(unsigned int maxExpansions)
    {
        maxExpansions_ = maxExpansions;
        invalidate();
    }

    void LatticePlannerBase::setGoalThreshold(double threshold)
    {
        if (!std::isfinite(threshold))
            throw InputError(getName() + ": goal_threshold", "must be finite");
        goalThreshold_ = threshold;
        invalidate();
    }

    void LatticePlannerBase::setSnapDistance(double metres)
    {
        if (!(metres >= 0.0) || !std::isfinite(metres))
            throw InputError(getName() + ": snap_distance", "must be finite and >= 0");
        snapDistance_ = metres;
        invalidate();
    }

    void LatticePlannerBase::setHeuristicName(const std::string& name)
    {
        const std::string lower = lowerCase(name);
        if (lower != "joint" && lower != "task" && lower != "bfs" && lower != "user")
            throw InputError(getName() + ": heuristic",
                             "unknown heuristic '" + name + "' (valid: joint, task, bfs, user)");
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

    void LatticePlannerBase::setLazyStates(bool lazy)
    {
        lazyStates_ = lazy;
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

    void LatticePlannerBase::setWorkspaceDistance(std::shared_ptr<WorkspaceDistance> distance)
    {
        workspace_ = std::move(distance);
        invalidate();
    }

    void LatticePlannerBase::setPlanarBase(std::shared_ptr<PlanarBaseDistance> distance, PlanarBaseDims dims,
                                           std::shared_ptr<PlanarBaseDistance> clearDistance)
    {
        if (distance && !dims.valid())
            throw InputError(getName() + ": planar base", "the base's x and y dimensions are not valid");
        if (clearDistance && !distance)
            throw InputError(getName() + ": planar base", "a clearance floor distance needs the plain one");
        base_ = std::move(distance);
        baseClear_ = std::move(clearDistance);
        baseDims_ = dims;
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
        if (heuristicName_ == "bfs" && (!taskSpace_ || !workspace_))
            throw InputError(getName() + ": heuristic",
                             "'bfs' needs a TaskSpaceProvider and a WorkspaceDistance (a robot and a scene)");
        if (heuristicName_ == "user" && !userHeuristic_)
            throw InputError(getName() + ": heuristic", "'user' needs a heuristic function (setHeuristic)");

        LatticeGraphOptions options;
        options.taskSpace = taskSpace_;
        // Defaults: the paper's 0.1 m in task space; in joint space three long primitives.
        options.adaptiveThreshold =
            adaptiveThreshold_ >= 0.0 ? adaptiveThreshold_ : (taskSpace_ ? 0.1 : 3.0 * set.longestLength());
        options.goalThreshold = goalThreshold_ >= 0.0 ? goalThreshold_ : 2.0 * set.longestLength();
        options.maxNodes = maxNodes_;
        options.lazyStates = lazyStates_;
        options.snapDistance = taskSpace_ ? snapDistance_ : 0.0;
        heuristics_.reset();
        graph_ = std::make_unique<LatticeGraph>(std::move(lattice), std::move(set), std::move(options));
        queryStarted_ = false;
        configured_ = true;
    }

    void LatticePlannerBase::clear()
    {
        ob::Planner::clear();
        heuristics_.reset();
        queryStarted_ = false;
        if (graph_)
            configure();  // a fresh graph frees every node and resets the counters; the settings stay
    }

    bool LatticePlannerBase::beginQuery(const ob::PlannerTerminationCondition& ptc,
                                        const std::string& focalHeuristic, ob::PlannerStatus& status,
                                        const std::vector<std::string>& extraHeuristics, bool goalSearch)
    {
        if (!configured_ || !graph_)
            configure();
        queryStarted_ = false;
        heuristics_.reset();
        pis_.restart();
        queryProblem_ = pdef_;
        const ob::State* start = pis_.nextStart();
        if (start == nullptr)
        {
            OMPL_ERROR("%s: no valid start state", getName().c_str());
            status = ob::PlannerStatus::INVALID_START;
            return false;
        }
        graph_->reset(start);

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
        HeuristicChoice choice;
        choice.admissible = heuristicName_;
        choice.user = userHeuristic_;
        choice.focal = focalHeuristic;
        choice.taskSpace = taskSpace_;
        choice.workspace = workspace_;
        choice.extra = extraHeuristics;
        choice.goalSearch = goalSearch;
        choice.base = base_;
        choice.baseClear = baseClear_;
        choice.baseDims = baseDims_;
        choice.stop = [&ptc]
        {
            return ptc();
        };
        heuristics_ = std::make_unique<QueryHeuristics>(*graph_, choice, goalRegion_, exactGoalsOnly_);
        if (heuristics_->stopped())
        {
            // The time ran out while the workspace BFS was being built: no search without its heuristic.
            OMPL_INFORM("%s: the time ran out while the workspace distance was prepared", getName().c_str());
            status = ob::PlannerStatus::TIMEOUT;
            return false;
        }
        queryStarted_ = true;
        return true;
    }

    void LatticePlannerBase::publishPath(const std::vector<NodeId>& nodes)
    {
        auto path = std::make_shared<og::PathGeometric>(si_);
        for (NodeId n : nodes)
            path->append(graph_->nodes().state(n));
        pdef_->addSolutionPath(path, false, 0.0, getName());
    }

    ob::PlannerStatus LatticePlannerBase::unsolvedStatus(SearchOutcome outcome,
                                                         std::uint64_t expansions) const
    {
        const auto n = static_cast<unsigned long long>(expansions);
        switch (outcome)
        {
            case SearchOutcome::Exhausted:
                OMPL_INFORM(
                    "%s: the lattice is exhausted after %llu expansions: no solution exists on this "
                    "lattice (resolution, primitives)",
                    getName().c_str(), n);
#if OMPL_VERSION_VALUE >= 1006000
                return ob::PlannerStatus::INFEASIBLE;
#else
                return ob::PlannerStatus::ABORT;
#endif
            case SearchOutcome::NodeCap:
                OMPL_WARN("%s: node cap reached (max_nodes = %u); stopping without a solution",
                          getName().c_str(), maxNodes_);
                return ob::PlannerStatus::ABORT;
            case SearchOutcome::ExpansionBudget:
                OMPL_INFORM("%s: expansion budget used (max_expansions = %u); stopping without a solution",
                            getName().c_str(), maxExpansions_);
                return ob::PlannerStatus::ABORT;
            case SearchOutcome::Solved:
            case SearchOutcome::Timeout:
                break;
        }
        return ob::PlannerStatus::TIMEOUT;
    }

    std::uint64_t LatticePlannerBase::generated() const
    {
        return graph_ ? graph_->generated() : 0;
    }

    std::uint64_t LatticePlannerBase::stateChecks() const
    {
        return graph_ ? graph_->stateChecks() : 0;
    }

    std::uint64_t LatticePlannerBase::motionChecks() const
    {
        return graph_ ? graph_->motionChecks() : 0;
    }

    void LatticePlannerBase::addGraphProperties(ob::PlannerData& data) const
    {
        auto& p = data.properties;
        p["nodes INTEGER"] = std::to_string(graph_ ? graph_->nodes().size() : 0);
        p["state_checks INTEGER"] = std::to_string(graph_ ? graph_->stateChecks() : 0);
        p["motion_checks INTEGER"] = std::to_string(graph_ ? graph_->motionChecks() : 0);
        // The workspace BFS of the "bfs" heuristics (per query; the occupancy grid is built once per scene).
        p["heuristic_time REAL"] = std::to_string(heuristics_ ? heuristics_->workspaceSeconds() : 0.0);
    }
}  // namespace ompl_mgs
