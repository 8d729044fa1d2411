# libFuzzer harnesses for seahold's loaders of user files. A project of its own, configured
# with clang (scripts/fuzz.sh does it): the loaders' modules are rebuilt here with coverage
# instrumentation and address + undefined-behaviour sanitizers, apart from the normal build.
#   cmake -S tests/fuzz/libfuzzer -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.25)
project(seahold_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the libFuzzer harnesses need clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(SEAHOLD_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# Everything compiled here, seahold's modules included, carries coverage and the sanitizers;
# yaml-cpp itself is the system's (uninstrumented) library.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_compile_definitions(SEAHOLD_DATA_DIR="${SEAHOLD_ROOT}/data")

include(${SEAHOLD_ROOT}/cmake/seahold_module.cmake)
set(PROJECT_SOURCE_DIR ${SEAHOLD_ROOT})  # seahold_module() adds ${PROJECT_SOURCE_DIR}/src
foreach(module core vehicle camera rig io scene)
  add_subdirectory(${SEAHOLD_ROOT}/src/seahold/${module} ${CMAKE_BINARY_DIR}/${module})
endforeach()

add_library(seahold_fuzz_entry STATIC ../fuzz_entry.cpp)
target_include_directories(seahold_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(seahold_fuzz_entry PUBLIC seahold::io seahold::rig seahold::scene)

foreach(pair scenario_file:ScenarioFile scenario_set:ScenarioSet vehicle_file:VehicleFile rig_file:RigFile
             camera_file:CameraFile render_scenario:RenderScenario file_name:FileName)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 name)
  list(GET parts 1 enumerator)
  add_executable(fuzz_${name} fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE SEAHOLD_FUZZ_TARGET=${enumerator})
  target_link_libraries(fuzz_${name} PRIVATE seahold_fuzz_entry)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
