# One folder per module, each an OBJECT library ompl_mgs_<module> (see cmake/ompl_mgsModules.cmake).
# Data flows one way: a module depends only on modules above it in this file.
# planners/ (top level) comes after roots: the OMPL planners use the search, MGS and root-selection modules.
add_subdirectory(lattice)
add_subdirectory(search)
add_subdirectory(mgs)
add_subdirectory(robot)
add_subdirectory(scene)
add_subdirectory(roots)
add_subdirectory(${PROJECT_SOURCE_DIR}/planners ${PROJECT_BINARY_DIR}/planners)
add_subdirectory(setup)
add_subdirectory(view)
add_subdirectory(path)
add_subdirectory(scenarios)
add_subdirectory(benchmark)
