# Finds every dependency of ompl_mgs and gives OMPL a target where the installed OMPL has none.
# Included by the top-level CMakeLists.txt and by the installed ompl_mgsConfig.cmake, so that a consumer
# resolves exactly what the library was built against.
include(CMakeFindDependencyMacro)

find_dependency(ompl)
find_dependency(Eigen3 NO_MODULE)
find_dependency(fcl)
find_dependency(urdfdom)
find_dependency(assimp)
find_dependency(yaml-cpp)
find_dependency(nanoflann)
find_dependency(Boost COMPONENTS filesystem system serialization)

# OMPL 1.5/1.6 export variables only (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES); 1.7 exports ompl::ompl.
if(NOT TARGET ompl::ompl AND NOT TARGET ompl_mgs_deps::ompl)
  add_library(ompl_mgs_deps::ompl INTERFACE IMPORTED)
  set_target_properties(ompl_mgs_deps::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
elseif(TARGET ompl::ompl AND NOT TARGET ompl_mgs_deps::ompl)
  add_library(ompl_mgs_deps::ompl INTERFACE IMPORTED)
  set_target_properties(ompl_mgs_deps::ompl PROPERTIES INTERFACE_LINK_LIBRARIES ompl::ompl)
endif()

# urdfdom exports variables (its targets are not always usable); wrap them the same way.
if(NOT TARGET ompl_mgs_deps::urdfdom)
  add_library(ompl_mgs_deps::urdfdom INTERFACE IMPORTED)
  set_target_properties(ompl_mgs_deps::urdfdom PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${urdfdom_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${urdfdom_LIBRARIES}")
endif()
