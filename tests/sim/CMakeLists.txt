seahold_test(test_sim_outcome SOURCES outcome_test.cpp DEPS seahold::sim)
seahold_test(test_sim_point_sensor SOURCES point_sensor_test.cpp DEPS seahold::sim)
seahold_test(test_sim_run SOURCES run_test.cpp DEPS seahold::sim)
seahold_test(test_sim_faults SOURCES faults_test.cpp DEPS seahold::sim)
# The campaign's source is built here too, so its test does not wait for the experiments module.
seahold_test(test_sim_faults_campaign SOURCES faults_campaign_test.cpp ../../src/seahold/experiments/faults.cpp
             DEPS seahold::sim TBB::tbb fmt::fmt)
