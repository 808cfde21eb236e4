# One folder per module, each an OBJECT library ompl_mgs_<module> (see cmake/ompl_mgsModules.cmake).
# Data flows one way: a module depends only on modules above it in this file.
# planners/ (top level) comes after roots and before benchmark.
add_subdirectory(lattice)
add_subdirectory(search)
add_subdirectory(robot)
add_subdirectory(scene)
add_subdirectory(roots)
add_subdirectory(${PROJECT_SOURCE_DIR}/planners ${PROJECT_BINARY_DIR}/planners)
add_subdirectory(benchmark)
