# Each module (lattice, search, robot, scene, roots, benchmark, planners) is an OBJECT library, so its
# dependencies on the other modules are stated and checked, and a module's tests build without the rest.
# The installed library ompl_mgs is made of the objects of every module.

# ompl_mgs_add_module(NAME [DEPENDS other modules...] [LIBS external targets...])
# defines the OBJECT library ompl_mgs_<NAME> from every .cpp file in the calling folder, so that engineers add
# files to a module without editing its CMakeLists.txt. A folder without sources defines nothing.
function(ompl_mgs_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ompl_mgs_${name})
  add_library(${target} OBJECT ${sources})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${target} PUBLIC ompl_mgs_deps::ompl Eigen3::Eigen ${ARG_LIBS})
  foreach(dep IN LISTS ARG_DEPENDS)
    # Modules are added in data-flow order (src/CMakeLists.txt): a dependency must already exist.
    if(NOT TARGET ompl_mgs_${dep})
      message(FATAL_ERROR "module ${name} depends on ${dep}, which is not defined before it")
    endif()
    target_link_libraries(${target} PUBLIC ompl_mgs_${dep})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY OMPL_MGS_MODULES ${name})
  set_property(GLOBAL PROPERTY OMPL_MGS_MODULE_DEPS_${name} ${ARG_DEPENDS})
endfunction()

# The modules a module needs, itself first, then every module it depends on (transitively).
function(ompl_mgs_module_closure out)
  set(result "")
  set(todo ${ARGN})
  while(todo)
    list(POP_FRONT todo m)
    if(NOT m IN_LIST result)
      list(APPEND result ${m})
      get_property(deps GLOBAL PROPERTY OMPL_MGS_MODULE_DEPS_${m})
      list(APPEND todo ${deps})
    endif()
  endwhile()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# Links the objects of the given modules (and of what they depend on) into target.
# Object libraries do not pass their objects on transitively, hence the closure.
function(ompl_mgs_link_modules target)
  ompl_mgs_module_closure(mods ${ARGN})
  foreach(m IN LISTS mods)
    target_link_libraries(${target} PRIVATE ompl_mgs_${m})
  endforeach()
endfunction()

# The one installed library, ompl_mgs (alias ompl_mgs::ompl_mgs), holding every module.
function(ompl_mgs_finalize_library)
  get_property(mods GLOBAL PROPERTY OMPL_MGS_MODULES)
  set(objects "")
  foreach(m IN LISTS mods)
    list(APPEND objects $<TARGET_OBJECTS:ompl_mgs_${m}>)
  endforeach()
  if(NOT mods)
    message(FATAL_ERROR "ompl_mgs: no module has sources")
  endif()
  add_library(ompl_mgs SHARED ${objects})
  add_library(ompl_mgs::ompl_mgs ALIAS ompl_mgs)
  set_target_properties(ompl_mgs PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(ompl_mgs PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Usage requirements of every module (external libraries only; the objects are in ompl_mgs itself).
  foreach(m IN LISTS mods)
    get_target_property(libs ompl_mgs_${m} INTERFACE_LINK_LIBRARIES)
    foreach(l IN LISTS libs)
      if(l AND NOT l MATCHES "^ompl_mgs_[a-z]+$")
        target_link_libraries(ompl_mgs PUBLIC ${l})
      endif()
    endforeach()
  endforeach()
endfunction()
