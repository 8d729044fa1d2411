seahold_module(camera
  SOURCES pinhole.cpp
  DEPS seahold::core)
