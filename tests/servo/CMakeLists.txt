seahold_test(test_servo_interaction_matrix SOURCES interaction_matrix_test.cpp DEPS seahold::servo)
seahold_test(test_servo_task_function SOURCES task_function_test.cpp DEPS seahold::servo)
seahold_test(test_servo_pid SOURCES pid_test.cpp DEPS seahold::servo)
seahold_test(test_servo_control_law SOURCES control_law_test.cpp DEPS seahold::servo)
