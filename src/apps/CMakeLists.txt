# The programs are thin: they parse flags and call the library.
#   mgs_plan, mgs_benchmark  the two user programs (installed)
#   bench_*.cpp              micro-benchmarks (validity checks/s, MGS overhead, ...), one program each, not installed
#   tool_*.cpp               developer tools (scenario generators, ...), one program each, not installed
find_package(CLI11 REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tool_*.cpp)
foreach(src ${CMAKE_CURRENT_SOURCE_DIR}/mgs_plan.cpp ${CMAKE_CURRENT_SOURCE_DIR}/mgs_benchmark.cpp ${bench_sources} ${tool_sources})
  if(EXISTS ${src})
    get_filename_component(app ${src} NAME_WE)
    add_executable(${app} ${src})
    target_link_libraries(${app} PRIVATE ompl_mgs CLI11::CLI11)
    target_compile_options(${app} PRIVATE -Wall -Wextra -Wpedantic)
    target_compile_definitions(${app} PRIVATE OMPL_MGS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  endif()
endforeach()
