#include <ompl_mgs/CommaList.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/search/FocalHeuristic.h>

#include <algorithm>

namespace ompl_mgs
{
    const std::vector<std::string>& focalHeuristicNames()
    {
        static const std::vector<std::string> names{"task_joint", "task",  "bfs",
                                                    "bfs_joint",  "joint", "joint_clear"};
        return names;
    }

    std::vector<std::string> focalHeuristicList(const std::string& text, const std::string& where)
    {
        const auto& names = focalHeuristicNames();
        std::string known = "auto";
        for (const std::string& n : names)
            known += ", " + n;
        if (text == "auto")
            return {"auto"};
        std::vector<std::string> list;
        for (const std::string& name : splitCommaList(text))
        {
            if (name == "auto")
                throw InputError(where, "'auto' stands alone, not in a list ('" + text + "')");
            if (std::find(names.begin(), names.end(), name) == names.end())
                throw InputError(where, "unknown '" + name + "' (known: " + known +
                                            "; several, comma-separated, are taken in turn)");
            if (std::find(list.begin(), list.end(), name) != list.end())
                throw InputError(where, "'" + name + "' is listed twice in '" + text + "'");
            list.push_back(name);
        }
        if (list.size() > MAX_FOCAL_ORDERS)
            throw InputError(where, "at most " + std::to_string(MAX_FOCAL_ORDERS) + " names, got " +
                                        std::to_string(list.size()) + " in '" + text + "'");
        return list;
    }

    void checkFocalHeuristicName(const std::string& text, const std::string& where)
    {
        focalHeuristicList(text, where);
    }

    namespace
    {
        /// The joint term of FOCAL's orders: base-aware with a mobile base (floor: base or baseClear).
        std::unique_ptr<Heuristic> jointTerm(const FocalHeuristicQuery& query,
                                             const std::shared_ptr<const PlanarBaseDistance>& floor)
        {
            if (floor && query.baseDims.valid() && !query.goalValues.empty())
                return std::make_unique<BaseAwareJointDistanceHeuristic>(
                    *query.lattice, query.scale, query.baseDims, floor, query.goalValues.front());
            auto joint = std::make_unique<JointDistanceHeuristic>(*query.lattice, query.scale);
            for (const double* values : query.goalValues)
                joint->addGoal(values);
            return joint;
        }
    }  // namespace

    std::unique_ptr<Heuristic> makeFocalHeuristic(const std::string& name, const FocalHeuristicQuery& query)
    {
        if (focalHeuristicList(name, "focal_heuristic").size() != 1)
            throw InputError("focal_heuristic", "one name expected here, got the list '" + name + "'");
        const bool withBase = query.base && query.baseDims.valid() && !query.goalValues.empty();
        if (name == "joint_clear" && query.baseClear && withBase && query.exactGoals)
            return jointTerm(query, query.baseClear);
        if (name == "joint" || name == "joint_clear")
            return withBase && query.exactGoals ? jointTerm(query, query.base) : nullptr;
        if (!query.taskSpace || query.goalStates.empty())
            return withBase && query.exactGoals ? jointTerm(query, query.base) : nullptr;
        std::unique_ptr<Heuristic> task;
        const bool bfs = (name == "bfs" || name == "bfs_joint") && query.workspace;
        if (bfs)
            task = std::make_unique<WorkspaceDistanceHeuristic>(query.taskSpace, query.workspace,
                                                                query.workspace->cellSize());  // metres
        else
        {
            auto euclidean = std::make_unique<TaskSpaceHeuristic>(query.taskSpace, 1.0);
            for (const ompl::base::State* goal : query.goalStates)
                euclidean->addGoal(goal);
            task = std::move(euclidean);
        }
        if (name == "task" || name == "bfs" || !query.exactGoals)
            return task;
        std::unique_ptr<Heuristic> joint = jointTerm(query, query.base);
        const double taskAtStart = task->estimate(query.start, query.startValues);
        const double jointAtStart = joint->estimate(query.start, query.startValues);
        const double weight = jointAtStart / std::max(taskAtStart, FOCAL_MIN_START_TASK_DISTANCE);
        return std::make_unique<WeightedSumHeuristic>(std::move(joint), std::move(task), weight);
    }
}  // namespace ompl_mgs
