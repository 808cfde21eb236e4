# The plan view: a self-contained HTML page of a query, its path and the planner's search (docs/viewer.md).
ompl_mgs_add_module(view DEPENDS planners mgs search roots scene robot LIBS yaml-cpp fcl)
# The page's template, script and the vendored three.js (third_party/three) are compiled in.
set(view_assets
  ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.html
  ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js
  ${PROJECT_SOURCE_DIR}/third_party/three/three.module.min.js
  ${PROJECT_SOURCE_DIR}/third_party/three/OrbitControls.js
  ${PROJECT_SOURCE_DIR}/third_party/three/LICENSE)
set(view_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp)
add_custom_command(OUTPUT ${view_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${view_assets_cpp} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${view_assets} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the plan view's page and three.js")
target_sources(ompl_mgs_view PRIVATE ${view_assets_cpp})
target_include_directories(ompl_mgs_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
