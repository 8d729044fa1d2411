seahold_module(sim
  SOURCES outcome.cpp point_sensor.cpp plane_estimator.cpp run.cpp
  DEPS seahold::io seahold::vehicle seahold::geometry seahold::servo seahold::camera fmt::fmt nlohmann_json::nlohmann_json)
