cmake_minimum_required(VERSION 3.16)
project(ompl_mgs VERSION 0.1.0 DESCRIPTION "Multi-Graph Search planners for OMPL" LANGUAGES CXX)

# Everything builds as C++17 with warnings on; no compiler extensions so the code stays portable.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_MGS_BUILD_TESTS "Build the Catch2 tests" ON)
option(OMPL_MGS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_MGS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; everything instrumented)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(OMPL_MGS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OMPL_MGS_FUZZ needs clang (scripts/fuzz.sh sets CXX=clang++)")
  endif()
  # Coverage for libFuzzer and sanitizers in the library's code too; the targets link libFuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(OMPL_MGS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# The same file finds the dependencies here and in an installed package's config (see cmake/ompl_mgsConfig.cmake.in).
include(ompl_mgsDependencies)
include(ompl_mgsModules)

add_subdirectory(src)
ompl_mgs_finalize_library()
add_subdirectory(src/apps)

if(OMPL_MGS_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_MGS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(ompl_mgsInstall)
