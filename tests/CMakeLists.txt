# The tests' precompiled header: the libraries' headers and GoogleTest's (cmake/seahold_module.cmake).
if(SEAHOLD_PCH)
  seahold_pch_carrier(seahold_pch_test HEADERS ${SEAHOLD_PCH_HEADERS} <gtest/gtest.h> DEPS Eigen3::Eigen GTest::gtest)
endif()
# One folder per module, mirroring src/seahold; each folder adds its own seahold_test() targets.
foreach(module core allocation environment vehicle rig camera geometry scene tracking servo io sim sitl experiments apps)
  if((module IN_LIST seahold_modules OR module STREQUAL "apps") AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
