seahold_test(test_io_scenario SOURCES scenario_test.cpp DEPS seahold::io)
seahold_test(test_io_atomic_file SOURCES atomic_file_test.cpp DEPS seahold::io)
seahold_test(test_io_data_paths SOURCES data_paths_test.cpp DEPS seahold::io)
