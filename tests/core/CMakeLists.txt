seahold_test(test_core_rotation SOURCES rotation_test.cpp DEPS seahold::core)
seahold_test(test_core_pose SOURCES pose_test.cpp DEPS seahold::core)
seahold_test(test_core_random SOURCES random_test.cpp DEPS seahold::core)
seahold_test(test_core_error SOURCES error_test.cpp DEPS seahold::core)
