seahold_module(experiments
  SOURCES sweep.cpp ch3.cpp ch5.cpp ch6.cpp ch7.cpp faults.cpp
  DEPS seahold::sim seahold::io seahold::rig seahold::scene seahold::tracking TBB::tbb fmt::fmt
       nlohmann_json::nlohmann_json)
