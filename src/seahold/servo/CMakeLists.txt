seahold_module(servo
  SOURCES interaction_matrix.cpp task_function.cpp pid.cpp control_law.cpp wrench_law.cpp
  DEPS seahold::core)
