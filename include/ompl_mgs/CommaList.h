#pragma once
// "a,b,c" as its items, empty ones kept ("a,,b" has three, "" has one), so that a reader can name an empty
// item as the typo it is instead of skipping it.

#include <algorithm>
#include <string>
#include <vector>

namespace ompl_mgs
{
    inline std::vector<std::string> splitCommaList(const std::string& text)
    {
        std::vector<std::string> items;
        for (std::size_t begin = 0; begin <= text.size();)
        {
            const std::size_t end = std::min(text.find(',', begin), text.size());
            items.push_back(text.substr(begin, end - begin));
            begin = end + 1;
        }
        return items;
    }
}  // namespace ompl_mgs
