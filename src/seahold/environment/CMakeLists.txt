seahold_module(environment
  SOURCES gauss_markov.cpp current_profile.cpp current.cpp
  DEPS seahold::core fmt::fmt)
