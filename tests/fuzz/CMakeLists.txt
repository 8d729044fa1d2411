# The replay test: every seed and regression input of the libFuzzer harnesses
# (tests/fuzz/libfuzzer, scripts/fuzz.sh) through the same entry functions, in the normal build.
if(TARGET seahold_io AND TARGET seahold_rig AND TARGET seahold_scene)
  seahold_test(test_fuzz_replay SOURCES replay_test.cpp fuzz_entry.cpp DEPS seahold::io seahold::rig seahold::scene)
  target_include_directories(test_fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_fuzz_replay PRIVATE SEAHOLD_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
