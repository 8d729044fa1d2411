#pragma once
// Robust homography against gross outliers (R3.6; named in 4.4.2 and 6.4): RANSAC or LMedS on
// minimal 4-point samples, then a normalised-DLT refit (homography.hpp) on the inliers.
//
// Co-ordinates and convention as in homography.hpp: normalised co-ordinates, m~_c ~ H m~_d.
// The residual of a correspondence is its forward transfer error r_i = |m_c - pi(H m~_d)|
// (normalised units, i.e. pixels / focal length); a point that H maps behind the camera
// ((H m~_d)_3 <= 0) is an outlier.
//   - RANSAC: the sample with the most points of r_i < inlier_threshold wins; the number of
//     iterations adapts to the inlier ratio w found so far, N = log(1 - confidence) / log(1 - w^4),
//     capped at max_iterations.
//   - LMedS: the sample with the least median of r_i^2 wins; inliers are the points with
//     r_i < 2.5 sigma, sigma = 1.4826 (1 + 5 / (n - 4)) sqrt(median) (Rousseeuw), with
//     sigma no smaller than a tenth of inlier_threshold so that exact data keep their inliers.
// The inlier set is then refitted by DLT and re-classified until it stops changing (at most
// refit_rounds times). Every random draw comes from the Rng passed in.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/core/result.hpp"

namespace seahold::geometry {

enum class RobustMethod { Ransac, LMedS };

struct RobustHomographyOptions {
  RobustMethod method = RobustMethod::Ransac;
  double inlier_threshold = 0.005;  ///< normalised units (4 px at a focal length of 800 px)
  int max_iterations = 1000;
  double confidence = 0.999;        ///< RANSAC's adaptive stop
  int min_inliers = 4;              ///< fewer inliers is a TooFewInliers failure (>= 4)
  int refit_rounds = 3;
  HomographyFitOptions dlt{};
  std::optional<std::string> validate() const;
};

struct RobustHomographyFit {
  Mat3 H = Mat3::Identity();              ///< DLT refit on the inliers, normalised as in homography.hpp
  std::vector<std::uint8_t> inlier;       ///< 1 for an inlier, per correspondence
  int num_inliers = 0;
  int iterations = 0;                     ///< samples drawn
  double rms_inlier_error = 0.0;          ///< RMS transfer error of the inliers, normalised units
};

/// Robust fit of H (see above). Fails with TooFewPoints (n < 4), NonFiniteInput,
/// DegenerateConfiguration (no sample gave a homography) or TooFewInliers.
/// Precondition: m_d.size() == m_c.size(), options valid.
core::Result<RobustHomographyFit> fitHomographyRobust(std::span<const Vec2> m_d, std::span<const Vec2> m_c, Rng& rng,
                                                const RobustHomographyOptions& options = {});

}  // namespace seahold::geometry
