#pragma once
// The list of benchmark queries: every scene/request pair of every problem set, in a fixed order (sets in
// configuration order, queries by id), each base query followed by its perturbed copies; and the selection of
// a part of it (first N per scenario, every N-th query for one shard).

#include <ompl_mgs/benchmark/BenchmarkConfig.h>

#include <string>
#include <vector>

namespace ompl_mgs
{
    struct QuerySpec
    {
        std::string scenario;
        std::string id;       ///< digits: NNNN of a MotionBenchMaker pair, else the 1-based position, 4 wide
        std::string scene;    ///< scene YAML path
        std::string request;  ///< request YAML path
        unsigned int perturbation{0};  ///< 0 for the query itself, k >= 1 for its k-th perturbed copy

        /// scenario_id, or scenario_id_pKK for a perturbed copy: the experiment and log file name.
        std::string experimentName() const;
        /// scenario_id: the same for a query and its perturbed copies.
        std::string baseName() const;
    };

    /// Every base query of the configuration. A MotionBenchMaker folder pairs sceneNNNN.yaml with
    /// requestNNNN.yaml (other files are ignored); a scene without its request, a request without its scene
    /// or an empty folder throws InputError naming the folder.
    std::vector<QuerySpec> listQueries(const BenchmarkConfig& config);

    /// Keeps the first `perScenario` queries of every scenario (0 keeps all).
    std::vector<QuerySpec> firstQueriesPerScenario(const std::vector<QuerySpec>& queries,
                                                   unsigned int perScenario);

    /// Each query followed by its `count` perturbed copies.
    std::vector<QuerySpec> withPerturbedCopies(const std::vector<QuerySpec>& queries, unsigned int count);

    /// One of `count` disjoint shards: the queries at positions index, index + count, ... (0 <= index <
    /// count).
    struct Shard
    {
        unsigned int index{0};
        unsigned int count{1};

        /// Parses "I/N". @throws InputError naming `where` on anything else
        static Shard parse(const std::string& text, const std::string& where);
        std::vector<QuerySpec> select(const std::vector<QuerySpec>& queries) const;
    };
}  // namespace ompl_mgs
