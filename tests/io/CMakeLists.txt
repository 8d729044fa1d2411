seahold_test(test_io_scenario SOURCES scenario_test.cpp DEPS seahold::io)
seahold_test(test_io_atomic_file SOURCES atomic_file_test.cpp DEPS seahold::io)
seahold_test(test_io_file_names SOURCES file_names_test.cpp DEPS seahold::io)
