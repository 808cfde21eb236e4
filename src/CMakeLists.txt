# One folder per module; each defines ompl_mgs_<module> with ompl_mgs_add_module (cmake/ompl_mgsModules.cmake).
# Order follows the data flow; a module only depends on modules listed before it.
foreach(module lattice search robot scene roots benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
