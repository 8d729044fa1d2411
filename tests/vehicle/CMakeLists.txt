# The model tests load the shipped vehicle files, so they compile the loader in directly.
set(vehicle_file_src ${PROJECT_SOURCE_DIR}/src/seahold/io/vehicle_file.cpp)
seahold_test(test_vehicle_kinematics SOURCES kinematics_test.cpp DEPS seahold::vehicle)
seahold_test(test_vehicle_six_dof SOURCES six_dof_model_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
seahold_test(test_vehicle_surge_sway SOURCES surge_sway_model_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
seahold_test(test_vehicle_propagator SOURCES propagator_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
seahold_test(test_vehicle_thrusters SOURCES thrusters_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
seahold_test(test_vehicle_capacity SOURCES capacity_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
seahold_test(test_vehicle_file SOURCES vehicle_file_test.cpp ${vehicle_file_src} DEPS seahold::vehicle yaml-cpp)
