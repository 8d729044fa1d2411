seahold_test(test_environment_current SOURCES gauss_markov_test.cpp current_profile_test.cpp current_test.cpp
             DEPS seahold::environment)
