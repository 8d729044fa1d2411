seahold_module(io
  SOURCES data_paths.cpp file_names.cpp yaml_file.cpp image_file.cpp rig_file.cpp atomic_file.cpp csv_writer.cpp mcap_writer.cpp yaml_tree.cpp scenario_reader.cpp scenario.cpp faults.cpp camera_file.cpp vehicle_file.cpp current_reader.cpp
  DEPS seahold::core seahold::environment seahold::camera seahold::vehicle seahold::rig yaml-cpp)
