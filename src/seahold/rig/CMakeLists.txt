seahold_module(rig
  SOURCES rig_params.cpp stepper_axis.cpp cartesian_rig.cpp emulation.cpp
  DEPS seahold::core seahold::vehicle fmt::fmt)
