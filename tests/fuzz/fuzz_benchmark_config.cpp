// libFuzzer target: the benchmark configuration reader and the query list made from it (MotionBenchMaker
// folder pairing, selection, perturbed copies, shards). Relative paths resolve against benchmark_configs/ of
// the source tree, so that the configurations there (the seed corpus) find their robots and folders.

#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <ompl_mgs/benchmark/QuerySet.h>

#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_mgs_fuzz::run(
        data, size,
        [](const std::string& input)
        {
            const ompl_mgs::BenchmarkConfig config =
                ompl_mgs::parseBenchmarkConfig(input, "cfg.yaml", OMPL_MGS_FUZZ_CONFIG_DIR);
            const std::vector<ompl_mgs::QuerySpec> queries = ompl_mgs::listQueries(config);
            const auto selected = ompl_mgs::firstQueriesPerScenario(queries, 3);
            ompl_mgs::Shard shard;
            shard.count = 2;
            shard.select(ompl_mgs::withPerturbedCopies(selected, config.perturbation.count));
        });
}
