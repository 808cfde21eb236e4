# cmake --install: headers, the library, the programs and an exported package, so that another project writes
#   find_package(ompl_mgs REQUIRED)
#   target_link_libraries(app PRIVATE ompl_mgs::ompl_mgs)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ompl_mgs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ompl_mgs EXPORT ompl_mgsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(app mgs_plan mgs_benchmark)
  if(TARGET ${app})
    install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_mgs)

set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_mgs)
install(EXPORT ompl_mgsTargets NAMESPACE ompl_mgs:: DESTINATION ${cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ompl_mgsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ompl_mgsConfig.cmake INSTALL_DESTINATION ${cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_mgsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_mgsConfig.cmake ${PROJECT_BINARY_DIR}/ompl_mgsConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/ompl_mgsDependencies.cmake DESTINATION ${cmake_dir})
