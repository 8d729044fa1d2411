seahold_module(io
  SOURCES data_paths.cpp file_names.cpp atomic_file.cpp csv_writer.cpp yaml_tree.cpp scenario.cpp vehicle_file.cpp
  DEPS seahold::core seahold::camera seahold::vehicle yaml-cpp)
