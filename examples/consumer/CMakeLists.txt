# A project outside seahold using its installed CMake package:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<seahold install prefix>
cmake_minimum_required(VERSION 3.25)
project(seahold_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(seahold 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seahold::seahold)
