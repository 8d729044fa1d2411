seahold_module(geometry
  SOURCES hartley.cpp null_vector.cpp homography.cpp robust_homography.cpp tsai_decomposition.cpp
          depth_ratio.cpp fundamental.cpp planar_motion_estimator.cpp homography_quality.cpp
  DEPS seahold::core Eigen3::Eigen fmt::fmt)
