seahold_module(tracking
  SOURCES feature.cpp patch.cpp selection.cpp klt.cpp x84.cpp consistency.cpp tracker.cpp relocaliser.cpp
  DEPS seahold::core seahold::camera seahold::geometry fmt::fmt ${OpenCV_LIBS})
