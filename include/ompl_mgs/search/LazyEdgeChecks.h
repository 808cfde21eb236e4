#pragma once
// The checks of lazy edge evaluation, shared by every search (docs/search_core.md, "Lazy edges"): successors
// are relaxed without a motion check, and the edge parent -> node is checked when the node is chosen for
// expansion; a failing edge re-parents the node from its best other offer (EdgeOffers). Verdicts go to the
// graph's EdgeValidity, so no motion is checked twice in a query.
//
// A Tree is one search's records seen through four calls:
//   double g(NodeId) const;  NodeId parent(NodeId) const;
//   void reparent(NodeId);   // after its parent edge failed: the best remaining offer (requeued), or none
//                            // (also when the node's own state is invalid)
//   void requeue(NodeId);    // back to the queue with its current g
// `symmetric`: a verdict known for the reverse edge counts too (MGS walks merged edges both ways).

#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/search/SearchRecords.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace ompl_mgs
{
    /// Checks id's parent edge (once per query). Valid: true. Invalid: the verdict is kept, invalidEdges
    /// counted, id re-parented through tree.reparent, false. A root is fine while its g is finite.
    template <class Tree>
    bool checkParentEdge(LatticeGraph& graph, Tree& tree, NodeId id, bool symmetric,
                         std::uint64_t& invalidEdges)
    {
        const NodeId p = tree.parent(id);
        if (p == INVALID_NODE)
            return std::isfinite(tree.g(id));
        EdgeValidity& edges = graph.edges();
        const EdgeState known = symmetric ? edges.stateEither(p, id) : edges.state(p, id);
        if (known == EdgeState::Valid)
            return true;
        if (known != EdgeState::Invalid && !graph.invalid(id) && graph.checkMotion(p, id))
        {
            edges.setState(p, id, EdgeState::Valid);
            return true;
        }
        edges.setState(p, id, EdgeState::Invalid);
        ++invalidEdges;
        // With lazy states the motion may have failed at its end: one state check tells, and an invalid node
        // is never offered again (Tree::reparent drops it).
        graph.checkNode(id);
        tree.reparent(id);
        return false;
    }

    /// Checks every edge of the path to goal (most are known valid). On the first invalid one the node after
    /// it is re-parented, the goal goes back to the queue (unless it was that node) and the answer is false:
    /// the search continues and finds the goal again through a checked way.
    template <class Tree>
    bool verifyPath(LatticeGraph& graph, Tree& tree, const SearchRecords& records, NodeId goal,
                    bool symmetric, std::uint64_t& invalidEdges)
    {
        const std::vector<NodeId> path = reconstructPath(records, goal);
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            if (checkParentEdge(graph, tree, path[i], symmetric, invalidEdges))
                continue;
            if (path[i] != goal)
                tree.requeue(goal);
            return false;
        }
        return true;
    }
}  // namespace ompl_mgs
