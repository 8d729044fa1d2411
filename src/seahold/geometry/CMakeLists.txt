seahold_module(geometry
  SOURCES result.cpp hartley.cpp null_vector.cpp homography.cpp robust_homography.cpp tsai_decomposition.cpp
          depth_ratio.cpp fundamental.cpp
  DEPS seahold::core Eigen3::Eigen)
