# The OMPL Planner subclasses (headers in include/ompl_mgs/planners) and the planner registry.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
endif()
