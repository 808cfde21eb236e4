#pragma once
// How a lattice search run ended (the planners map it to an OMPL PlannerStatus).

namespace ompl_mgs
{
    enum class SearchOutcome
    {
        Solved,
        Exhausted,        ///< the queue is empty: no solution on this lattice
        NodeCap,          ///< the graph reached max_nodes
        ExpansionBudget,  ///< max_expansions reached
        Timeout
    };
}  // namespace ompl_mgs
