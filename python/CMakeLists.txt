# The seahold Python module: build/<preset>/python/seahold/ holds the pure-Python package
# (python/seahold/*.py, copied) and the compiled extension _seahold, so
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import seahold"
# works straight after the build. The module links the same static libraries as the CLI.
set(seahold_python_dir ${PROJECT_BINARY_DIR}/python/seahold)

pybind11_add_module(seahold_python MODULE
  src/module.cpp src/python_law.cpp src/run_bindings.cpp src/vision_bindings.cpp
  src/simulation_bindings.cpp)
set_target_properties(seahold_python PROPERTIES OUTPUT_NAME _seahold LIBRARY_OUTPUT_DIRECTORY ${seahold_python_dir})
target_link_libraries(seahold_python PRIVATE seahold::experiments seahold::sim seahold::io seahold::scene
                      seahold::tracking seahold::geometry fmt::fmt ${OpenCV_LIBS})

# The pure-Python layer, copied next to the extension at build time.
file(GLOB seahold_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seahold/*.py)
foreach(src ${seahold_python_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(TARGET seahold_python POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${seahold_python_dir}/${name})
endforeach()

# pytest suite (python/tests), one CTest test per file so that CTest runs them in parallel.
if(SEAHOLD_BUILD_TESTS)
  file(GLOB seahold_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${seahold_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SEAHOLD_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SEAHOLD_CLI=$<TARGET_FILE:seahold>;SEAHOLD_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEAHOLD_BUILD_DIR=${PROJECT_BINARY_DIR}"
      TIMEOUT 300)
  endforeach()
endif()

# `cmake --install` puts the package in P/lib/python3/dist-packages/seahold (Debian's layout:
# importable with PYTHONPATH=P/lib/python3/dist-packages, or directly for P = /usr).
set(SEAHOLD_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Install folder of the seahold Python package")
install(TARGETS seahold_python LIBRARY DESTINATION ${SEAHOLD_PYTHON_INSTALL_DIR}/seahold)
install(FILES ${seahold_python_sources} DESTINATION ${SEAHOLD_PYTHON_INSTALL_DIR}/seahold)
