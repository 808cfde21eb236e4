#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl_mgs/planners/BestFirstPlanner.h>
#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/QueryHeuristics.h>

namespace ob = ompl::base;

namespace ompl_mgs
{
    BestFirstPlanner::BestFirstPlanner(const ob::SpaceInformationPtr& si, const std::string& name)
        : LatticePlannerBase(si, name)
    {
        addPlannerProgressProperty("expansions INTEGER",
                                   [this] { return std::to_string(search_ ? search_->expansions() : 0); });
    }

    BestFirstPlanner::~BestFirstPlanner() = default;

    std::uint64_t BestFirstPlanner::expansions() const
    {
        return search_ ? search_->expansions() : 0;
    }

    std::uint64_t BestFirstPlanner::lazyInvalidEdges() const
    {
        return search_ ? search_->lazyInvalidEdges() : 0;
    }

    void BestFirstPlanner::clear()
    {
        search_.reset();
        queue_.reset();
        LatticePlannerBase::clear();
    }

    ob::PlannerStatus BestFirstPlanner::solve(const ob::PlannerTerminationCondition& ptc)
    {
        checkValidity();
        if (!queryStarted() || !search_)
        {
            search_.reset();
            queue_.reset();
            ob::PlannerStatus status;
            if (!beginQuery(ptc, focalHeuristicName(), status, extraHeuristicNames()))
                return status;
            BestFirstSettings settings;
            settings.lazyEdges = getLazyEdges();
            settings.reopen = getReopen();
            settings.maxExpansions = getMaxExpansions();
            settings.logExpansions = logExpansions_;
            queue_ = makeQueue(heuristics());
            search_ =
                std::make_unique<BestFirstSearch>(mutableGraph(), *queue_, searchGoalRegion(), settings);
            search_->begin();
        }
        const bool wasSolved = search_->solution() != INVALID_NODE;
        const SearchOutcome outcome = search_->run(ptc);
        if (outcome != SearchOutcome::Solved)
            return unsolvedStatus(outcome, search_->expansions());
        if (!wasSolved)
            OMPL_INFORM("%s: solution of cost %g after %llu expansions, %zu nodes", getName().c_str(),
                        search_->records().g(search_->solution()),
                        static_cast<unsigned long long>(search_->expansions()), graph()->nodes().size());
        publishPath(reconstructPath(search_->records(), search_->solution()));
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void BestFirstPlanner::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        addGraphProperties(data);
        data.properties["expansions INTEGER"] = std::to_string(search_ ? search_->expansions() : 0);
        data.properties["generated INTEGER"] = std::to_string(graph() ? graph()->generated() : 0);
        data.properties["lazy_invalid_edges INTEGER"] =
            std::to_string(search_ ? search_->lazyInvalidEdges() : 0);
        if (!search_)
            return;
        const NodeTable& nodes = graph()->nodes();
        const SearchRecords& records = search_->records();
        data.addStartVertex(ob::PlannerDataVertex(nodes.state(graph()->startNode())));
        for (NodeId g : graph()->goalNodes())
            if (records.status(g) != NodeStatus::Unseen)
                data.addGoalVertex(ob::PlannerDataVertex(nodes.state(g)));
        for (NodeId id = 0; id < records.size(); ++id)
        {
            // Lazy states: a node seen before its check failed is not a vertex (unchecked ones are, as in
            // OMPL's lazy planners).
            if (records.status(id) == NodeStatus::Unseen || graph()->invalid(id))
                continue;
            const NodeId p = records.parent(id);
            if (p == INVALID_NODE)
                data.addVertex(ob::PlannerDataVertex(nodes.state(id)));
            else
                data.addEdge(ob::PlannerDataVertex(nodes.state(p)), ob::PlannerDataVertex(nodes.state(id)),
                             ob::PlannerDataEdge(), ob::Cost(records.g(id) - records.g(p)));
        }
    }
}  // namespace ompl_mgs
