#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/QuerySet.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    std::string QuerySpec::baseName() const
    {
        return scenario + "_" + id;
    }

    std::string QuerySpec::experimentName() const
    {
        if (perturbation == 0)
            return baseName();
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "_p%02u", perturbation);
        return baseName() + suffix;
    }

    namespace
    {
        std::string positionId(std::size_t position)
        {
            char id[24];
            std::snprintf(id, sizeof id, "%04zu", position);
            return id;
        }

        std::vector<QuerySpec> folderQueries(const ProblemSetSpec& set, const std::string& configFile)
        {
            static const std::regex sceneName("scene([0-9]+)\\.yaml");
            static const std::regex requestName("request([0-9]+)\\.yaml");
            // Ordered maps: the directory listing order is arbitrary, the query order must not be.
            std::map<std::string, std::string> scenes;
            std::map<std::string, std::string> requests;
            for (const fs::directory_entry& entry : fs::directory_iterator(set.folder))
            {
                const std::string name = entry.path().filename().string();
                std::smatch m;
                if (std::regex_match(name, m, sceneName))
                    scenes[m[1]] = entry.path().string();
                else if (std::regex_match(name, m, requestName))
                    requests[m[1]] = entry.path().string();
            }
            const std::string where = configFile + ": problems '" + set.folder + "'";
            if (scenes.empty() && requests.empty())
                throw InputError(where, "no sceneNNNN.yaml / requestNNNN.yaml pairs in the folder");
            std::vector<QuerySpec> queries;
            for (const auto& [id, scene] : scenes)
            {
                auto request = requests.find(id);
                if (request == requests.end())
                    throw InputError(where, "scene" + id + ".yaml has no request" + id + ".yaml");
                queries.push_back(QuerySpec{set.name, id, scene, request->second, 0});
            }
            for (const auto& entry : requests)
                if (scenes.count(entry.first) == 0)
                    throw InputError(where,
                                     "request" + entry.first + ".yaml has no scene" + entry.first + ".yaml");
            // Ids of different widths ("9" and "10") sort by value.
            std::stable_sort(queries.begin(), queries.end(),
                             [](const QuerySpec& a, const QuerySpec& b) {
                                 return a.id.size() != b.id.size() ? a.id.size() < b.id.size() : a.id < b.id;
                             });
            return queries;
        }
    }  // namespace

    std::vector<QuerySpec> listQueries(const BenchmarkConfig& config)
    {
        std::vector<QuerySpec> all;
        for (const ProblemSetSpec& set : config.problemSets)
        {
            if (!set.folder.empty())
            {
                std::vector<QuerySpec> q = folderQueries(set, config.file);
                all.insert(all.end(), q.begin(), q.end());
                continue;
            }
            for (std::size_t i = 0; i < set.queries.size(); ++i)
                all.push_back(
                    QuerySpec{set.name, positionId(i + 1), set.queries[i].scene, set.queries[i].request, 0});
        }
        return all;
    }

    std::vector<QuerySpec> firstQueriesPerScenario(const std::vector<QuerySpec>& queries,
                                                   unsigned int perScenario)
    {
        if (perScenario == 0)
            return queries;
        std::vector<QuerySpec> kept;
        std::map<std::string, unsigned int> taken;
        for (const QuerySpec& q : queries)
            if (taken[q.scenario]++ < perScenario)
                kept.push_back(q);
        return kept;
    }

    std::vector<QuerySpec> withPerturbedCopies(const std::vector<QuerySpec>& queries, unsigned int count)
    {
        std::vector<QuerySpec> all;
        all.reserve(queries.size() * (count + 1));
        for (const QuerySpec& q : queries)
        {
            all.push_back(q);
            for (unsigned int k = 1; k <= count; ++k)
            {
                QuerySpec copy = q;
                copy.perturbation = k;
                all.push_back(copy);
            }
        }
        return all;
    }

    Shard Shard::parse(const std::string& text, const std::string& where)
    {
        static const std::regex form("([0-9]{1,6})/([0-9]{1,6})");
        std::smatch m;
        if (!std::regex_match(text, m, form))
            throw InputError(where, "expected I/N (shard I of N, 0 <= I < N), got '" + text + "'");
        Shard shard{static_cast<unsigned int>(std::stoul(m[1])), static_cast<unsigned int>(std::stoul(m[2]))};
        if (shard.count == 0 || shard.index >= shard.count)
            throw InputError(where, "expected 0 <= I < N in I/N, got '" + text + "'");
        return shard;
    }

    std::vector<QuerySpec> Shard::select(const std::vector<QuerySpec>& queries) const
    {
        std::vector<QuerySpec> part;
        for (std::size_t i = index; i < queries.size(); i += count)
            part.push_back(queries[i]);
        return part;
    }
}  // namespace ompl_mgs
