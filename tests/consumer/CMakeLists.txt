# An out-of-tree consumer of the installed ompl_mgs package, built by tests/programs/package_consumer.sh.
# It is what a user's own project looks like: find_package + one target_link_libraries line.
cmake_minimum_required(VERSION 3.16)
project(ompl_mgs_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_mgs REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_mgs::ompl_mgs)
