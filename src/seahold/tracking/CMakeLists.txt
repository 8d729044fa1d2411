seahold_module(tracking
  SOURCES feature.cpp patch.cpp selection.cpp klt.cpp x84.cpp consistency.cpp tracker.cpp
  DEPS seahold::core seahold::camera ${OpenCV_LIBS})
