#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/FocalHeuristic.h>
#include <ompl_mgs/search/QueryHeuristics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ompl_mgs
{
    const std::string& validExtraHeuristics()
    {
        static const std::string names = "bfs, task, bfs_joint, task_joint";
        return names;
    }

    void checkExtraHeuristicName(const std::string& name, const std::string& where)
    {
        if (name != "bfs" && name != "task" && name != "bfs_joint" && name != "task_joint")
            throw InputError(where,
                             "unknown heuristic '" + name + "' (valid: " + validExtraHeuristics() + ")");
    }

    namespace
    {
        /// Drops the orders of a focal_heuristic list that would order FOCAL the same way as another listed
        /// one for this query: "joint_clear" without its floor is "joint"; for goal regions the *_joint
        /// orders are their task term alone; without a task space the end-effector orders are the joint
        /// distance.
        void foldEquivalentOrders(std::vector<std::string>& names, bool clearFloor, bool exactGoals,
                                  bool taskSpace)
        {
            const auto listed = [&](const char* name)
            {
                return std::find(names.begin(), names.end(), name) != names.end();
            };
            const auto drop = [&](auto&& which)
            {
                names.erase(std::remove_if(names.begin(), names.end(), which), names.end());
            };
            if (!clearFloor && listed("joint"))
                drop([](const std::string& n) { return n == "joint_clear"; });
            if (!exactGoals && listed("bfs"))
                drop([](const std::string& n) { return n == "bfs_joint"; });
            if (!exactGoals && listed("task"))
                drop([](const std::string& n) { return n == "task_joint"; });
            if (!taskSpace && listed("joint"))
                drop([](const std::string& n)
                     { return n == "task" || n == "task_joint" || n == "bfs" || n == "bfs_joint"; });
        }

        /// What "auto" is for the robot (FocalHeuristic.h).
        const char* autoFocalOrders(bool mobileBase, bool workspace, bool goalSearch)
        {
            if (mobileBase)
                return AUTO_FOCAL_MOBILE_BASE;
            if (workspace)
                return goalSearch ? "bfs" : AUTO_ANCHOR_ONLY_ARM;
            return "joint";
        }
    }  // namespace

    QueryHeuristics::QueryHeuristics(const LatticeGraph& graph, const HeuristicChoice& choice,
                                     const ompl::base::GoalRegion* region, bool exactGoals)
        : graph_(graph)
    {
        const NodeTable& nodes = graph.nodes();
        const double scale = graph.primitives().costPerLength();
        const std::vector<NodeId>& goals = graph.goalNodes();
        const bool taskAvailable = choice.taskSpace && !goals.empty();
        const bool mobileBase = choice.base && choice.baseDims.valid() && !goals.empty() &&
                                static_cast<unsigned int>(std::max(choice.baseDims.x, choice.baseDims.y)) <
                                    graph.lattice().dimension();
        std::vector<std::string> focalNames = focalHeuristicList(choice.focal, "focal_heuristic");
        // "auto": what we measured best for the robot (FocalHeuristic.h).
        if (focalNames == std::vector<std::string>{"auto"})
            focalNames = focalHeuristicList(
                autoFocalOrders(mobileBase, taskAvailable && choice.workspace, choice.goalSearch),
                "focal_heuristic");
        const bool wantsClear =
            std::find(focalNames.begin(), focalNames.end(), "joint_clear") != focalNames.end();
        // Any "bfs" or "bfs_joint" among the focal orders or the extra queues.
        const auto namesBfs = [](const std::vector<std::string>& names)
        {
            return std::any_of(names.begin(), names.end(),
                               [](const std::string& n) { return n == "bfs" || n == "bfs_joint"; });
        };
        const bool wantsWorkspace =
            choice.admissible == "bfs" || namesBfs(focalNames) || namesBfs(choice.extra);
        if (wantsWorkspace && taskAvailable && choice.workspace)
        {
            // The goal's end-effector positions (for pose goals the IK samples, all at the target).
            const auto t0 = std::chrono::steady_clock::now();
            std::vector<std::array<double, 3>> positions;
            for (NodeId g : goals)
            {
                std::array<double, 3> p{};
                choice.taskSpace->endEffectorPosition(nodes.state(g), p.data());
                positions.push_back(p);
            }
            stopped_ = !choice.workspace->prepareUntil(positions, choice.stop);
            if (!stopped_)
                workspace_ = choice.workspace;
            workspaceSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        std::shared_ptr<PlanarBaseDistance> base, baseClear;
        if (mobileBase)
        {
            const auto t0 = std::chrono::steady_clock::now();
            const double* g = nodes.values(goals.front());
            choice.base->prepare(g[choice.baseDims.x], g[choice.baseDims.y]);
            base = choice.base;
            // Goal regions have no joint terms (FocalHeuristic.h), so there the clear floor would go unused.
            if (wantsClear && choice.baseClear && exactGoals)
            {
                choice.baseClear->prepare(g[choice.baseDims.x], g[choice.baseDims.y]);
                baseClear = choice.baseClear;
            }
            workspaceSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        foldEquivalentOrders(focalNames, baseClear != nullptr, exactGoals, taskAvailable);
        // One long primitive's cost per cell: unit edges count cells, as the paper's baselines do.
        const double perCell = graph.primitives().costPerLength() * graph.primitives().longestLength();
        const auto jointDistance = [&]()
        {
            auto joint = std::make_unique<JointDistanceHeuristic>(graph.lattice(), scale);
            for (NodeId g : goals)
                joint->addGoal(nodes.values(g));
            return joint;
        };
        for (const std::string& name : choice.extra)
        {
            // "X_joint" adds the joint distance to X: no plateau where the hand is at the goal and the arm is
            // not (joint goals), which X alone leaves to the anchor.
            checkExtraHeuristicName(name, "heuristics");
            const bool withJoint = name == "bfs_joint" || name == "task_joint";
            const std::string base = withJoint ? name.substr(0, name.size() - 6) : name;
            std::unique_ptr<Heuristic> h;
            if (base == "bfs" && workspace_)
                h = std::make_unique<WorkspaceDistanceHeuristic>(choice.taskSpace, workspace_, perCell);
            else if (taskAvailable)
            {
                const double cell = workspace_ ? workspace_->cellSize() : DEFAULT_TASK_CELL;
                auto task = std::make_unique<TaskSpaceHeuristic>(choice.taskSpace, perCell / cell);
                for (NodeId g : goals)
                    task->addGoal(nodes.state(g));
                h = std::move(task);
            }
            else
            {
                // No task space: the joint distance (inflated by the queue's weight like any other).
                extra_.push_back(jointDistance());
                continue;
            }
            if (withJoint)
                h = std::make_unique<WeightedSumHeuristic>(jointDistance(), std::move(h), 1.0);
            extra_.push_back(std::move(h));
        }
        extraCaches_.resize(extra_.size());
        if (choice.admissible == "bfs" && workspace_)
            admissible_ = std::make_unique<WorkspaceDistanceHeuristic>(choice.taskSpace, workspace_, perCell);
        else if (choice.admissible == "user")
        {
            if (!choice.user)
                throw InputError("heuristic", "'user' needs a heuristic function (setHeuristic)");
            admissible_ = std::make_unique<FunctionHeuristic>(choice.user);
        }
        else if (choice.admissible == "task" && taskAvailable)
        {
            auto task = std::make_unique<TaskSpaceHeuristic>(choice.taskSpace, 1.0);
            for (NodeId g : goals)
                task->addGoal(nodes.state(g));
            admissible_ = std::move(task);
            focals_.resize(1);  // FOCAL orders by the task-space heuristic too
            focalCaches_.resize(1);
            return;
        }
        else if (!goals.empty())
        {
            auto joint = std::make_unique<JointDistanceHeuristic>(graph.lattice(), scale);
            for (NodeId g : goals)
                joint->addGoal(nodes.values(g));
            admissible_ = std::move(joint);
        }
        else
        {
            if (region == nullptr)
                throw InputError("heuristic", "a goal without goal states must be a GoalRegion");
            admissible_ = std::make_unique<GoalDistanceHeuristic>(region, scale);
        }

        FocalHeuristicQuery query;
        query.lattice = &graph.lattice();
        query.scale = scale;
        query.taskSpace = choice.taskSpace;
        query.start = nodes.state(graph.startNode());
        query.startValues = nodes.values(graph.startNode());
        for (NodeId g : goals)
        {
            query.goalStates.push_back(nodes.state(g));
            query.goalValues.push_back(nodes.values(g));
        }
        query.exactGoals = exactGoals;
        query.workspace = workspace_;
        query.base = base;
        query.baseClear = baseClear;
        query.baseDims = choice.baseDims;
        for (const std::string& name : focalNames)
            focals_.push_back(makeFocalHeuristic(name, query));
        focalNames_ = focalNames;
        focalCaches_.resize(focals_.size());
    }

    double QueryHeuristics::cached(std::vector<double>& cache, const Heuristic& heuristic, NodeId id)
    {
        if (id >= cache.size())
            cache.resize(std::max<std::size_t>(graph_.nodes().size(), std::size_t(id) + 1),
                         std::numeric_limits<double>::quiet_NaN());
        double& value = cache[id];
        if (std::isnan(value))
            value = heuristic.estimate(graph_.nodes().state(id), graph_.nodes().values(id));
        return value;
    }
}  // namespace ompl_mgs
