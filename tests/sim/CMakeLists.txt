seahold_test(test_sim_outcome SOURCES outcome_test.cpp DEPS seahold::sim)
seahold_test(test_sim_point_sensor SOURCES point_sensor_test.cpp DEPS seahold::sim)
seahold_test(test_sim_run SOURCES run_test.cpp DEPS seahold::sim)
seahold_test(test_sim_faults SOURCES faults_test.cpp DEPS seahold::sim)
