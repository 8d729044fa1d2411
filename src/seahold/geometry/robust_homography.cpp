#include "seahold/geometry/robust_homography.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace seahold::geometry {

namespace {

/// Squared forward transfer error; infinity for a point mapped behind the camera.
double squaredResidual(const Mat3& H, const Vec2& md, const Vec2& mc) {
  const Vec3 q = H * md.homogeneous();
  if (!(q(2) > 0.0)) return std::numeric_limits<double>::infinity();
  return (mc - q.hnormalized()).squaredNorm();
}

int classify(const Mat3& H, std::span<const Vec2> m_d, std::span<const Vec2> m_c, double threshold2,
             std::vector<std::uint8_t>& inlier) {
  int count = 0;
  for (std::size_t i = 0; i < m_d.size(); ++i) {
    const bool in = squaredResidual(H, m_d[i], m_c[i]) < threshold2;
    inlier[i] = in ? 1 : 0;
    count += in ? 1 : 0;
  }
  return count;
}

std::array<int, 4> drawSample(Rng& rng, int n) {
  std::array<int, 4> idx{};
  for (int k = 0; k < 4; ++k) {
    bool fresh = false;
    while (!fresh) {
      idx[static_cast<std::size_t>(k)] = rng.uniformInt(0, n - 1);
      fresh = std::find(idx.begin(), idx.begin() + k, idx[static_cast<std::size_t>(k)]) == idx.begin() + k;
    }
  }
  return idx;
}

}  // namespace

std::optional<std::string> RobustHomographyOptions::validate() const {
  if (!(inlier_threshold > 0.0 && std::isfinite(inlier_threshold)))
    return "inlier_threshold must be positive, got " + std::to_string(inlier_threshold);
  if (max_iterations < 1) return "max_iterations must be at least 1, got " + std::to_string(max_iterations);
  if (!(confidence > 0.0 && confidence < 1.0)) return "confidence must lie in (0, 1), got " + std::to_string(confidence);
  if (min_inliers < 4) return "min_inliers must be at least 4, got " + std::to_string(min_inliers);
  if (refit_rounds < 1) return "refit_rounds must be at least 1, got " + std::to_string(refit_rounds);
  return dlt.validate();
}

core::Result<RobustHomographyFit> fitHomographyRobust(std::span<const Vec2> m_d, std::span<const Vec2> m_c, Rng& rng,
                                                const RobustHomographyOptions& options) {
  SEAHOLD_CHECK(m_d.size() == m_c.size(), "fitHomographyRobust: point sets differ in size");
  const auto invalid = options.validate();
  SEAHOLD_CHECK(!invalid, invalid.value_or(""));
  using R = core::Result<RobustHomographyFit>;
  const int n = static_cast<int>(m_d.size());
  if (n < 4) return R::failed(core::Failure::TooFewPoints, "a homography needs at least 4 correspondences");
  for (int i = 0; i < n; ++i)
    if (!m_d[static_cast<std::size_t>(i)].allFinite() || !m_c[static_cast<std::size_t>(i)].allFinite())
      return R::failed(core::Failure::NonFiniteInput, "a point co-ordinate is not finite");

  const double threshold2 = options.inlier_threshold * options.inlier_threshold;
  std::vector<double> residual2(static_cast<std::size_t>(n));
  std::array<Vec2, 4> sd, sc;

  Mat3 best_H = Mat3::Identity();
  bool found = false;
  int best_count = -1;
  double best_median = std::numeric_limits<double>::infinity();
  int iterations = 0;
  int needed = options.max_iterations;
  while (iterations < needed) {
    ++iterations;
    const auto idx = drawSample(rng, n);
    for (std::size_t k = 0; k < 4; ++k) {
      sd[k] = m_d[static_cast<std::size_t>(idx[k])];
      sc[k] = m_c[static_cast<std::size_t>(idx[k])];
    }
    const auto fit = fitHomographyDlt(sd, sc, options.dlt);
    if (!fit) continue;
    for (int i = 0; i < n; ++i)
      residual2[static_cast<std::size_t>(i)] = squaredResidual(fit->H, m_d[static_cast<std::size_t>(i)], m_c[static_cast<std::size_t>(i)]);
    if (options.method == RobustMethod::Ransac) {
      const int count = static_cast<int>(std::count_if(residual2.begin(), residual2.end(), [&](double r) { return r < threshold2; }));
      if (count > best_count) {
        best_count = count;
        best_H = fit->H;
        found = true;
        const double w = static_cast<double>(count) / n;
        const double p_fail = 1.0 - w * w * w * w;
        if (p_fail <= 0.0) {
          needed = iterations;
        } else if (p_fail < 1.0) {
          const double N = std::log(1.0 - options.confidence) / std::log(p_fail);
          needed = std::min(options.max_iterations, static_cast<int>(std::ceil(std::max(N, 1.0))));
        }
      }
    } else {
      auto mid = residual2.begin() + n / 2;
      std::nth_element(residual2.begin(), mid, residual2.end());
      if (*mid < best_median) {
        best_median = *mid;
        best_H = fit->H;
        found = true;
      }
    }
  }
  if (!found) return R::failed(core::Failure::DegenerateConfiguration, "no 4-point sample gave a homography");

  double inlier2 = threshold2;
  if (options.method == RobustMethod::LMedS) {
    const double sigma = std::max(1.4826 * (1.0 + 5.0 / std::max(n - 4, 1)) * std::sqrt(best_median),
                                  0.1 * options.inlier_threshold);
    inlier2 = (2.5 * sigma) * (2.5 * sigma);
  }

  RobustHomographyFit out;
  out.inlier.assign(static_cast<std::size_t>(n), 0);
  out.iterations = iterations;
  out.H = best_H;
  out.num_inliers = classify(best_H, m_d, m_c, inlier2, out.inlier);

  std::vector<Vec2> in_d, in_c;
  in_d.reserve(static_cast<std::size_t>(n));
  in_c.reserve(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> next(static_cast<std::size_t>(n));
  for (int round = 0; round < options.refit_rounds && out.num_inliers >= 4; ++round) {
    in_d.clear();
    in_c.clear();
    for (int i = 0; i < n; ++i)
      if (out.inlier[static_cast<std::size_t>(i)]) {
        in_d.push_back(m_d[static_cast<std::size_t>(i)]);
        in_c.push_back(m_c[static_cast<std::size_t>(i)]);
      }
    const auto refit = fitHomographyDlt(in_d, in_c, options.dlt);
    if (!refit) break;
    const int count = classify(refit->H, m_d, m_c, inlier2, next);
    out.H = refit->H;
    const bool same = next == out.inlier;
    out.inlier.swap(next);
    out.num_inliers = count;
    if (same) break;
  }
  if (out.num_inliers < options.min_inliers)
    return R::failed(core::Failure::TooFewInliers, "fewer inliers than min_inliers");

  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    if (out.inlier[static_cast<std::size_t>(i)])
      sum += squaredResidual(out.H, m_d[static_cast<std::size_t>(i)], m_c[static_cast<std::size_t>(i)]);
  out.rms_inlier_error = std::sqrt(sum / out.num_inliers);
  return out;
}

}  // namespace seahold::geometry
