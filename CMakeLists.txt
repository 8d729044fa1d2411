cmake_minimum_required(VERSION 3.25)
project(seahold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SEAHOLD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEAHOLD_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video calib3d features2d)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

# The Python module (python/): on by default when Debian's pybind11 is installed. It is built
# against /usr/bin/python3 (the interpreter with numpy), not whichever python3 is first on PATH.
if(NOT DEFINED SEAHOLD_PYTHON OR SEAHOLD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
set(seahold_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(seahold_python_default ON)
endif()
option(SEAHOLD_PYTHON "Build the seahold Python module (needs pybind11 and numpy)" ${seahold_python_default})
if(SEAHOLD_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "SEAHOLD_PYTHON needs /usr/bin/python3 with numpy and pybind11 (bash scripts/setup.sh)")
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion)
# Eigen's fixed-size types are aligned; keep the same ABI in every target.
add_compile_definitions(SEAHOLD_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

include(GNUInstallDirs)
include(cmake/seahold_module.cmake)

# Modules in data-flow order; each folder defines seahold_<module> and seahold::<module>.
# SEAHOLD_MODULES restricts the build to some of them (and their tests), for partial builds.
set(SEAHOLD_ALL_MODULES core vehicle rig camera geometry scene tracking servo io sim experiments)
set(SEAHOLD_MODULES "${SEAHOLD_ALL_MODULES}" CACHE STRING "Modules to build")
foreach(module ${SEAHOLD_ALL_MODULES})
  if(module IN_LIST SEAHOLD_MODULES AND EXISTS ${CMAKE_SOURCE_DIR}/src/seahold/${module}/CMakeLists.txt)
    add_subdirectory(src/seahold/${module})
  endif()
endforeach()

if(TARGET seahold_experiments AND EXISTS ${CMAKE_SOURCE_DIR}/apps/seahold/CMakeLists.txt)
  add_subdirectory(apps/seahold)
endif()

if(SEAHOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

include(cmake/seahold_package.cmake)

if(SEAHOLD_PYTHON)
  add_subdirectory(python)
endif()

if(SEAHOLD_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
