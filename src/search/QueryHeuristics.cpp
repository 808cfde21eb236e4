#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/FocalHeuristic.h>
#include <ompl_mgs/search/QueryHeuristics.h>

#include <cmath>
#include <limits>

namespace ompl_mgs
{
    QueryHeuristics::QueryHeuristics(const LatticeGraph& graph, const HeuristicChoice& choice,
                                     const ompl::base::GoalRegion* region, bool exactGoals)
        : graph_(graph)
    {
        const NodeTable& nodes = graph.nodes();
        const double scale = graph.primitives().costPerLength();
        const std::vector<NodeId>& goals = graph.goalNodes();
        const bool taskAvailable = choice.taskSpace && !goals.empty();
        if (choice.admissible == "user")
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
            return;  // FOCAL orders by the task-space heuristic too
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
        focal_ = makeFocalHeuristic(choice.focal, query);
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
