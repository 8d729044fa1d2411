seahold_test(test_experiments_sweep SOURCES sweep_test.cpp DEPS seahold::experiments)
