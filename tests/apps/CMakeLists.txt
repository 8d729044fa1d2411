# CLI-level tests: they run the built `seahold` binary as a child process.
if(TARGET seahold)
  foreach(name malformed_input lifecycle determinism run_folder sweep_cli track_no_estimate)
    seahold_test(test_apps_${name} SOURCES ${name}_test.cpp DEPS ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
    target_compile_definitions(test_apps_${name} PRIVATE SEAHOLD_EXE="$<TARGET_FILE:seahold>")
    add_dependencies(test_apps_${name} seahold)
  endforeach()
endif()

# The replay of the fuzzing corpus and regressions (tests/fuzz) through the loaders.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/CMakeLists.txt)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fuzz ${CMAKE_CURRENT_BINARY_DIR}/../fuzz)
endif()
