# Precompiled headers (SEAHOLD_PCH, on by default): the standard and Eigen headers that nearly
# every translation unit includes are compiled once for all the libraries (seahold_pch_lib) and
# once, with GoogleTest's, for all the tests (seahold_pch_test, tests/CMakeLists.txt), not once
# per file. A target whose flags differ from its carrier's still builds: GCC then reads the
# headers as text.
option(SEAHOLD_PCH "Precompile the headers most files include" ON)
set(SEAHOLD_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <memory> <optional>
    <string> <string_view> <utility> <vector> <Eigen/Core> <Eigen/Geometry>)
# seahold_pch_carrier(TARGET HEADERS ... DEPS ...): an object library whose only job is to
# compile the precompiled header that other targets reuse (target_precompile_headers REUSE_FROM).
function(seahold_pch_carrier target)
  cmake_parse_arguments(ARG "" "" "HEADERS;DEPS" ${ARGN})
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/${target}.cpp CONTENT "// The carrier of ${target}'s precompiled header.\n")
  add_library(${target} OBJECT ${CMAKE_BINARY_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  target_precompile_headers(${target} PRIVATE ${ARG_HEADERS})
endfunction()
if(SEAHOLD_PCH)
  seahold_pch_carrier(seahold_pch_lib HEADERS ${SEAHOLD_PCH_HEADERS} DEPS Eigen3::Eigen)
  set_target_properties(seahold_pch_lib PROPERTIES POSITION_INDEPENDENT_CODE ${SEAHOLD_PYTHON})
endif()

# seahold_module(NAME SOURCES ... DEPS ...)
# One static library per module, seahold_<NAME>, aliased seahold::<NAME>.
# Public headers live beside their sources and are included as <seahold/NAME/file.hpp>.
# With SEAHOLD_PYTHON the libraries are compiled position independent (-fPIC), as the Python
# module links them into a shared object; executables keep their flags.
function(seahold_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(seahold_${name} STATIC ${ARG_SOURCES})
  set_target_properties(seahold_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${SEAHOLD_PYTHON})
  add_library(seahold::${name} ALIAS seahold_${name})
  target_include_directories(seahold_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(seahold_${name} PUBLIC ${ARG_DEPS})
  if(SEAHOLD_PCH)
    target_precompile_headers(seahold_${name} REUSE_FROM seahold_pch_lib)
  endif()
  # Installed as seahold::NAME (cmake/seahold_package.cmake): the library and its public headers.
  set_target_properties(seahold_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS seahold_${name} EXPORT seaholdTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/seahold/${name}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seahold/${name}
          FILES_MATCHING PATTERN "*.hpp")
  set_property(GLOBAL APPEND PROPERTY SEAHOLD_INSTALLED_MODULES seahold_${name})
endfunction()

# seahold_test(NAME SOURCES ... DEPS ...): one GoogleTest executable registered with CTest.
# A test whose NAME matches SEAHOLD_TEST_SKIP (a regex, empty by default) is neither built nor
# registered: the sanitizer preset uses it to leave out the long experiment reproductions.
set(SEAHOLD_TEST_SKIP "" CACHE STRING "Regex of test executables not to build")
function(seahold_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(SEAHOLD_TEST_SKIP AND name MATCHES "${SEAHOLD_TEST_SKIP}")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  if(SEAHOLD_PCH)
    target_precompile_headers(${name} REUSE_FROM seahold_pch_test)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SEAHOLD_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()
