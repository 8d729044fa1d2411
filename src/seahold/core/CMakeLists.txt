seahold_module(core
  SOURCES rotation.cpp pose.cpp error.cpp random.cpp result.cpp
  DEPS Eigen3::Eigen)
