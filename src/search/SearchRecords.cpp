#include <ompl_mgs/search/SearchRecords.h>

#include <algorithm>
#include <stdexcept>

namespace ompl_mgs
{
    std::vector<NodeId> reconstructPath(const SearchRecords& records, NodeId last)
    {
        std::vector<NodeId> path;
        for (NodeId id = last; id != INVALID_NODE; id = records.parent(id))
        {
            if (path.size() > records.size())
                throw std::logic_error("reconstructPath: the parent pointers form a cycle");
            path.push_back(id);
        }
        std::reverse(path.begin(), path.end());
        return path;
    }
}  // namespace ompl_mgs
