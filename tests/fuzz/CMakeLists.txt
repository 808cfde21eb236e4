# libFuzzer targets (docs/fuzzing.md), built only with -DOMPL_MGS_FUZZ=ON and clang: the URDF + SRDF loader, the
# scene and request YAML readers and the benchmark configuration reader. The whole build is instrumented
# (top-level CMakeLists.txt); scripts/fuzz.sh builds them in build/fuzz, makes the seed corpora and runs them.
set(fuzz_targets "")
function(ompl_mgs_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;MODULES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE
    OMPL_MGS_FUZZ_MESH_DIR="${PROJECT_SOURCE_DIR}/tests/robot/urdf_corpus"
    OMPL_MGS_FUZZ_PANDA_DIR="${PROJECT_SOURCE_DIR}/robots/panda"
    OMPL_MGS_FUZZ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/benchmark_configs")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  if(ARG_MODULES)
    ompl_mgs_link_modules(${name} ${ARG_MODULES})
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(fuzz_targets ${fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

ompl_mgs_add_fuzz_target(fuzz_robot MODULES robot)
ompl_mgs_add_fuzz_target(fuzz_scene MODULES scene)
ompl_mgs_add_fuzz_target(fuzz_request MODULES scene)
# The configuration reader and the query list need nothing of the benchmark module but these two files (and
# the scene module's parser of the checking modes).
ompl_mgs_add_fuzz_target(fuzz_benchmark_config
  SOURCES ${PROJECT_SOURCE_DIR}/src/benchmark/BenchmarkConfig.cpp ${PROJECT_SOURCE_DIR}/src/benchmark/QuerySet.cpp
          ${PROJECT_SOURCE_DIR}/src/scene/ValidityOptions.cpp
  LIBS yaml-cpp ompl_mgs_deps::ompl Eigen3::Eigen)
add_custom_target(fuzz_targets DEPENDS ${fuzz_targets})
