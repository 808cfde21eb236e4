# The benchmark runner over ompl::tools::Benchmark: configuration, query sets, logs, run properties, database.
ompl_mgs_add_module(benchmark DEPENDS setup view path planners scene roots LIBS yaml-cpp)
