# cosim as an installable CMake package (README.md, "Using cosim as a library"):
#   cmake --install build --prefix P
# puts the public headers under P/include/cosim/, the layer libraries under P/lib/, the
# expression module under P/lib/cosim/ and the CMake files under P/lib/cmake/cosim/, from which find_package(cosim) imports cosim::<layer> and the
# umbrella cosim::cosim. Included by the top CMakeLists.txt after the layer folders.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

# cosim/version.hpp (core's): the version of project(cosim VERSION ...).
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/cosim/version.hpp @ONLY)
target_include_directories(cosim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)

# Every layer library (cosim_add_library), and cosim::cosim linking all of them.
get_property(cosim_libraries GLOBAL PROPERTY COSIM_LIBRARIES)
add_library(cosim_all INTERFACE)
add_library(cosim::cosim ALIAS cosim_all)
set_target_properties(cosim_all PROPERTIES EXPORT_NAME cosim)
target_link_libraries(cosim_all INTERFACE ${cosim_libraries})

set(cosim_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cosim)
install(TARGETS ${cosim_libraries} cosim_all EXPORT cosimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The expression module that cosim::models loads (models/CMakeLists.txt), in P/lib/cosim/.
install(TARGETS cosim_expr LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/cosim)
# include/, as the libraries' INSTALL_INTERFACE include directory says.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cosim ${PROJECT_BINARY_DIR}/include/cosim
        DESTINATION include FILES_MATCHING PATTERN "*.hpp")
install(EXPORT cosimTargets NAMESPACE cosim:: DESTINATION ${cosim_cmake_dir})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cosimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cosimConfig.cmake
                              INSTALL_DESTINATION ${cosim_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cosimConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cosimConfig.cmake
              ${PROJECT_BINARY_DIR}/cosimConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/cosimArchives.cmake
        DESTINATION ${cosim_cmake_dir})
