seahold_test(test_core_rotation SOURCES rotation_test.cpp DEPS seahold::core)
seahold_test(test_core_pose SOURCES pose_test.cpp DEPS seahold::core)
seahold_test(test_core_result SOURCES result_test.cpp DEPS seahold::core)
