#include <ompl_mgs/InputError.h>
#include <ompl_mgs/mgs/detail/SubGraphEdges.h>

#include <string>

namespace ompl_mgs
{
    SubGraphAdjacency::SubGraphAdjacency(const SubGraphEdges& edges, std::size_t nodeCount)
        : offsets_(nodeCount + 1, 0)
    {
        // Counting sort by endpoint: each edge appears in the rows of both its ends.
        for (const SubGraphEdge& e : edges.all())
        {
            if (e.a >= nodeCount || e.b >= nodeCount)
                throw InputError("SubGraphAdjacency",
                                 "edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) +
                                     ") outside the node table of " + std::to_string(nodeCount));
            ++offsets_[std::size_t(e.a) + 1];
            ++offsets_[std::size_t(e.b) + 1];
        }
        for (std::size_t i = 1; i <= nodeCount; ++i)
            offsets_[i] += offsets_[i - 1];
        neighbours_.resize(offsets_[nodeCount]);
        std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
        for (const SubGraphEdge& e : edges.all())
        {
            neighbours_[fill[e.a]++] = Neighbour{e.b, e.cost};
            neighbours_[fill[e.b]++] = Neighbour{e.a, e.cost};
        }
    }
}  // namespace ompl_mgs
