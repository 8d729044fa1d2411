#pragma once
// Pinhole camera (4.8): a pixel p = A m, with m = [X/Z, Y/Z, 1] the normalised co-ordinates of
// a point expressed in the camera frame C (x right with the image columns, y down the rows,
// z along the optical axis) and
//
//        [ alpha_x   s       x0 ]
//    A = [ 0         alpha_y y0 ]
//        [ 0         0       1  ]
//
// Defaults are the underwater calibration of table 5.1 on a 512 x 512 image.
#include <optional>
#include <string>

#include "seahold/core/types.hpp"

namespace seahold::camera {

struct Intrinsics {
  double alpha_x = 801.6;  ///< focal length in pixels along the columns
  double alpha_y = 787.0;  ///< focal length in pixels along the rows
  double skew = 0.0;       ///< s of (4.8)
  double x0 = 292.1;       ///< principal point column, px
  double y0 = 242.6;       ///< principal point row, px
  int width = 512;
  int height = 512;

  Mat3 A() const;
  Mat3 Ainv() const;
  /// Empty when valid, else a sentence naming what is wrong.
  std::optional<std::string> validate() const;
};

/// Pixel of normalised co-ordinates m = (x, y): p = A [x y 1]^T.
Vec2 pixelFromNormalised(const Intrinsics& K, const Vec2& m);
/// Normalised co-ordinates of pixel p: m = A^-1 [u v 1]^T.
Vec2 normalisedFromPixel(const Intrinsics& K, const Vec2& p);
/// True if pixel p lies inside [0, width) x [0, height), shrunk by margin px on each side.
bool insideImage(const Intrinsics& K, const Vec2& p, double margin = 0.0);

/// Projection of p_c (a point in the camera frame); nullopt when Z <= min_depth (behind or on the
/// camera's plane), where no image exists.
std::optional<Vec2> projectNormalised(const Vec3& p_c, double min_depth = 1e-6);

}  // namespace seahold::camera
