seahold_test(test_experiments_sweep SOURCES sweep_test.cpp DEPS seahold::experiments)
seahold_test(test_experiments_ch5 SOURCES ch5_test.cpp DEPS seahold::experiments)
seahold_test(test_experiments_ch7 SOURCES ch7_test.cpp DEPS seahold::experiments)
seahold_test(test_experiments_faults SOURCES faults_test.cpp DEPS seahold::experiments)
