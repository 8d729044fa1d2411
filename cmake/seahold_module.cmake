# seahold_module(NAME SOURCES ... DEPS ...)
# One static library per module, seahold_<NAME>, aliased seahold::<NAME>.
# Public headers live beside their sources and are included as <seahold/NAME/file.hpp>.
function(seahold_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(seahold_${name} STATIC ${ARG_SOURCES})
  add_library(seahold::${name} ALIAS seahold_${name})
  target_include_directories(seahold_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(seahold_${name} PUBLIC ${ARG_DEPS})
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SEAHOLD_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()
