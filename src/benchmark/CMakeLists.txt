# Experiment runner over ompl::tools::Benchmark, post-processing, metrics.
ompl_mgs_add_module(benchmark DEPENDS planners scene roots LIBS yaml-cpp)
