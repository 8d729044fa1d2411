# The installable CMake package: `cmake --install build/release --prefix P` puts the public
# headers in P/include/seahold/<module>/, the static libraries in P/lib/ and
# P/lib/cmake/seahold/seaholdConfig.cmake, so that another project can
#   find_package(seahold REQUIRED)
#   target_link_libraries(app PRIVATE seahold::seahold)   # or one module: seahold::geometry
# The data folder (scenarios, vehicles, cameras, textures) goes to P/share/seahold/data; a program
# reads it from the source tree it was built from unless SEAHOLD_DATA_DIR names another.
include(CMakePackageConfigHelpers)

# seahold::seahold: every module built.
get_property(seahold_modules GLOBAL PROPERTY SEAHOLD_INSTALLED_MODULES)
add_library(seahold_all INTERFACE)
add_library(seahold::seahold ALIAS seahold_all)
target_link_libraries(seahold_all INTERFACE ${seahold_modules})
set_target_properties(seahold_all PROPERTIES EXPORT_NAME seahold)
install(TARGETS seahold_all EXPORT seaholdTargets)

set(seahold_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/seahold)
install(EXPORT seaholdTargets NAMESPACE seahold:: DESTINATION ${seahold_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/seaholdConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/seaholdConfig.cmake INSTALL_DESTINATION ${seahold_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/seaholdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/seaholdConfig.cmake ${PROJECT_BINARY_DIR}/seaholdConfigVersion.cmake
        DESTINATION ${seahold_cmake_dir})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seahold/data)

# The package test: install this build into a temporary prefix, build examples/consumer against it
# and run it. The sanitizer preset leaves it out (its libraries need the sanitizer's runtime).
option(SEAHOLD_TEST_PACKAGE "Test the installed package with examples/consumer" ON)
if(SEAHOLD_BUILD_TESTS AND SEAHOLD_TEST_PACKAGE AND TARGET seahold_experiments)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/package_test -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -P ${PROJECT_SOURCE_DIR}/cmake/test_package.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
endif()
