seahold_module(experiments
  SOURCES sweep.cpp ch6.cpp
  DEPS seahold::sim seahold::io TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)
