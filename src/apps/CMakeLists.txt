# The programs are thin: they parse flags and call the library.
find_package(CLI11 REQUIRED)
foreach(app mgs_plan mgs_benchmark)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}.cpp)
    add_executable(${app} ${app}.cpp)
    target_link_libraries(${app} PRIVATE ompl_mgs CLI11::CLI11)
    target_compile_options(${app} PRIVATE -Wall -Wextra -Wpedantic)
    set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  endif()
endforeach()
