# The model tests load the shipped vehicle files through the io module's loader.
seahold_test(test_vehicle_kinematics SOURCES kinematics_test.cpp DEPS seahold::vehicle)
seahold_test(test_vehicle_six_dof SOURCES six_dof_model_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_surge_sway SOURCES surge_sway_model_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_propagator SOURCES propagator_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_thrusters SOURCES thrusters_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_capacity SOURCES capacity_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_file SOURCES vehicle_file_test.cpp DEPS seahold::io)
seahold_test(test_vehicle_description SOURCES vehicle_description_test.cpp DEPS seahold::vehicle)
