seahold_module(vehicle
  SOURCES kinematics.cpp six_dof_model.cpp surge_sway_model.cpp thrusters.cpp propagator.cpp
          capacity.cpp vehicle_description.cpp thruster_allocator.cpp thrust_curve.cpp thruster_set.cpp
          thrust_allocator.cpp fossen_model.cpp fossen_capacity.cpp wrench_allocator.cpp
  DEPS seahold::core seahold::allocation Eigen3::Eigen Boost::headers)
