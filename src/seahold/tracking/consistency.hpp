#pragma once
// The consistency monitor (R4.3, 5.2.3): for each feature, the affine motion model (5.2)
//
//   delta(xi) = A xi + d,  A = I2 + D,   J(A xi + d) = I(xi)                     (5.4)
//
// is fitted between the FIRST frame's window I (xi in window co-ordinates, pixels from the
// feature's first position, in [-h, h]^2) and the current frame J, by minimising the
// dissimilarity (5.5) over z = [d11 d12 d21 d22 d1 d2]. The Gauss-Newton normal equations are
// T z = a of (5.6): with the gradient of the first window, T = sum_W s s^T,
// s = [u I_u, v I_u, u I_v, v I_v, I_u, I_v] (the same blocks U, V, Z as (5.6)), so T is
// computed once per feature at the first frame and inverted once (inverse compositional
// Gauss-Newton, Baker and Matthews 2004); each iteration samples J at A xi + d, forms
// a = sum_W s (J(A xi + d) - I(xi)) and composes the warp with the inverse of the increment.
//
// The residual of a feature is the RMS of J(A xi + d) - I(xi) over the window divided by the
// standard deviation of I over the window: a dimensionless dissimilarity (0 for a perfect match,
// about sqrt(2) for an unrelated window of the same contrast). Dividing by the contrast makes the
// residuals of windows of different contrast samples of one distribution (interpolation error
// and noise both grow with the window's gradients), which is what X84 assumes; the X84 rule
// (x84.hpp) over all features' residuals flags the outliers.
// With photometric normalisation (R4.6) J is first mapped to the first window's mean and
// standard deviation (a gain and an offset per window).
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "seahold/core/types.hpp"

namespace seahold::tracking {

/// The first frame's window of one feature and its precomputed (5.6) matrix.
struct AffineTemplate {
  std::vector<float> intensity, grad_u, grad_v;  ///< row-major window, grey and grey/px
  Eigen::Matrix<double, 6, 6> T_inv = Eigen::Matrix<double, 6, 6>::Zero();  ///< T^-1 of (5.6)
  Eigen::Matrix2d G_inv = Eigen::Matrix2d::Zero();  ///< G^-1 of (5.7): the translational block of T
  /// trace of the translation block of T^-1 over trace G^-1 (>= 1): how much noisier the affine
  /// fit's position is than the translational one's on this window (large on straight edges).
  double position_inflation = 1.0;
  double mean = 0.0, sd = 0.0;                   ///< of the window intensities
  /// sum_W s and sum_W I s (s of (5.6)), sum_W I^2: with them one pass over the warped window
  /// gives the normal equations and the residual for any gain and offset.
  double sum_s[6] = {0, 0, 0, 0, 0, 0}, sum_is[6] = {0, 0, 0, 0, 0, 0}, sum_i2 = 0.0;
  /// Current warp: pixel in the current frame = A xi + d; A = I2, d = first position at the start.
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Vec2 d = Vec2::Zero();
  bool valid = false;  ///< false if T is singular (a window without texture)
};

struct AffineFitOptions {
  int window = 21;
  int max_iterations = 10;
  double epsilon = 0.01;  ///< stop when the largest change of the window's corners is below this, px
  bool photometric_normalisation = false;
  /// Stop, with textured = false, when the warped current window's grey-level s.d. falls below
  /// a fifth of the template's (the registration against the reference windows; the thesis's
  /// monitor, which only judges, does not ask).
  bool require_texture = false;
};

struct AffineFitResult {
  double residual = 0.0;  ///< RMS of J(A xi + d) - I(xi) over sd of I (dimensionless)
  double rms_grey = 0.0;  ///< RMS of J(A xi + d) - I(xi), grey levels
  int iterations = 0;
  bool inside = true;     ///< false if the warped window left the current frame
  bool converged = false;
  /// False (with require_texture) when the warped current window's grey-level s.d. is below a
  /// fifth of the template's: the texture is gone there (a flat or occluded frame).
  bool textured = true;
};

/// Translational registration against the reference window warped by the current A (kept
/// fixed): minimises sum_W (J(A (xi + t) + d) - I(xi))^2 over t by inverse compositional
/// Gauss-Newton with the template's G of (5.7), d <- d - A G^-1 e. This is the translational
/// tracker of (5.7) run against the first frame's window instead of the previous frame's, so
/// its error does not accumulate over frames. `max_iterations` and `epsilon` (px) as for the
/// affine fit. Allocates nothing. Precondition: current is CV_8UC1 and tmpl.valid.
AffineFitResult fitTranslation(const cv::Mat& current, AffineTemplate& tmpl, const AffineFitOptions& options);

/// True when the window warped by (tmpl.A, tmpl.d) and its bilinear support lie in `current`.
bool warpInside(const cv::Mat& current, const AffineTemplate& tmpl, int window);

/// Builds the template of a feature at first_px in the first frame. Allocates (done once per
/// feature, at selection). Returns false if the window and its rim do not fit in the image.
bool makeAffineTemplate(const cv::Mat& first, const Vec2& first_px, int window, AffineTemplate& out);

/// Refines tmpl.A, tmpl.d against `current`, starting from the stored warp. Set tmpl.d to the
/// tracker's translational estimate beforehand to warm-start. Allocates nothing.
/// Precondition: current is CV_8UC1 and tmpl.valid.
AffineFitResult fitAffine(const cv::Mat& current, AffineTemplate& tmpl, const AffineFitOptions& options);

}  // namespace seahold::tracking
