#include "seahold/tracking/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "seahold/core/error.hpp"
#include "seahold/tracking/patch.hpp"

namespace seahold::tracking {

bool makeAffineTemplate(const cv::Mat& first, const Vec2& first_px, int window, AffineTemplate& out) {
  SEAHOLD_CHECK(first.type() == CV_8UC1, "makeAffineTemplate needs an 8-bit grey image");
  const int w = window, h = window / 2, wp = window + 2;
  out.valid = false;
  const double x = first_px.x() - h - 1, y = first_px.y() - h - 1;
  if (!patchInside(first, x, y, wp, wp)) return false;
  std::vector<float> padded(static_cast<std::size_t>(wp * wp));
  samplePatch(first, x, y, wp, wp, padded.data());
  const auto n = static_cast<std::size_t>(w * w);
  out.intensity.resize(n);
  out.grad_u.resize(n);
  out.grad_v.resize(n);
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  double sum = 0, sum2 = 0;
  std::fill(std::begin(out.sum_s), std::end(out.sum_s), 0.0);
  std::fill(std::begin(out.sum_is), std::end(out.sum_is), 0.0);
  for (int r = 0; r < w; ++r) {
    const float* row = padded.data() + (r + 1) * wp + 1;
    const double v = r - h;
    for (int c = 0; c < w; ++c) {
      const double u = c - h;
      const std::size_t k = static_cast<std::size_t>(r * w + c);
      const double iu = 0.5 * (row[c + 1] - row[c - 1]);
      const double iv = 0.5 * (row[c + wp] - row[c - wp]);
      out.intensity[k] = row[c];
      out.grad_u[k] = static_cast<float>(iu);
      out.grad_v[k] = static_cast<float>(iv);
      Eigen::Matrix<double, 6, 1> s;
      s << u * iu, v * iu, u * iv, v * iv, iu, iv;
      T.selfadjointView<Eigen::Lower>().rankUpdate(s);  // (5.6)
      for (int m = 0; m < 6; ++m) {
        out.sum_s[m] += s(m);
        out.sum_is[m] += row[c] * s(m);
      }
      sum += row[c];
      sum2 += static_cast<double>(row[c]) * row[c];
    }
  }
  T = T.selfadjointView<Eigen::Lower>();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(T);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
      ldlt.vectorD().minCoeff() <= 1e-9 * ldlt.vectorD().maxCoeff()) {
    return false;
  }
  out.T_inv = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
  out.G_inv = T.block<2, 2>(4, 4).inverse();  // positive definite: a principal block of T
  out.position_inflation = out.T_inv.block<2, 2>(4, 4).trace() / out.G_inv.trace();
  out.mean = sum / static_cast<double>(n);
  out.sum_i2 = sum2;
  out.sd = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - out.mean * out.mean));
  out.A.setIdentity();
  out.d = first_px;
  out.valid = true;
  return true;
}

namespace {

/// Gauss-Newton iterations of the affine (translation_only = false) or the translational
/// (true) inverse compositional fit; see the header.
AffineFitResult fitWarp(const cv::Mat& current, AffineTemplate& tmpl, const AffineFitOptions& options,
                        bool translation_only) {
  SEAHOLD_CHECK(current.type() == CV_8UC1, "fitAffine needs an 8-bit grey image");
  SEAHOLD_CHECK(tmpl.valid, "fitAffine needs a valid template");
  const int w = options.window, h = options.window / 2;
  const int n = w * w;
  AffineFitResult result;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (!warpInside(current, tmpl, w)) {
      result.inside = false;
      return result;
    }
    const float a11 = static_cast<float>(tmpl.A(0, 0)), a12 = static_cast<float>(tmpl.A(0, 1));
    const float a21 = static_cast<float>(tmpl.A(1, 0)), a22 = static_cast<float>(tmpl.A(1, 1));
    const float d1 = static_cast<float>(tmpl.d.x()), d2 = static_cast<float>(tmpl.d.y());
    // One pass: with e = g J + o - I, sum_W e s = g sum J s + o sum s - sum I s, and the
    // residual follows from sum J, sum J^2 and sum J I; g, o normalise J to I's mean and s.d.
    float js[6] = {0, 0, 0, 0, 0, 0};
    double sj = 0, sj2 = 0, sji = 0;
    const unsigned char* data = current.ptr<unsigned char>(0);
    const std::size_t step = current.step[0];
    for (int r = 0; r < w; ++r) {
      const float v = static_cast<float>(r - h);
      float x = -a11 * h + a12 * v + d1;  // the warped co-ordinates move by (a11, a21) a column
      float y = -a21 * h + a22 * v + d2;
      const float* tr = tmpl.intensity.data() + r * w;
      const float* gu = tmpl.grad_u.data() + r * w;
      const float* gv = tmpl.grad_v.data() + r * w;
      float bu0 = 0, bv0 = 0, bu = 0, bv = 0;
      double rj = 0, rj2 = 0, rji = 0;
      for (int c = 0; c < w; ++c, x += a11, y += a21) {
        const int i = static_cast<int>(x), j = static_cast<int>(y);
        const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
        const unsigned char* p0 = data + static_cast<std::size_t>(j) * step + i;
        const unsigned char* p1 = p0 + step;
        const float jv = (1.0f - fy) * (p0[0] + fx * (p0[1] - p0[0])) + fy * (p1[0] + fx * (p1[1] - p1[0]));
        const float eu = jv * gu[c], ev = jv * gv[c];
        const float u = static_cast<float>(c - h);
        bu0 += u * eu;
        bu += eu;
        bv0 += u * ev;
        bv += ev;
        rj += jv;
        rj2 += static_cast<double>(jv) * jv;
        rji += static_cast<double>(jv) * tr[c];
      }
      js[0] += bu0;
      js[1] += v * bu;
      js[2] += bv0;
      js[3] += v * bv;
      js[4] += bu;
      js[5] += bv;
      sj += rj;
      sj2 += rj2;
      sji += rji;
    }
    double gain = 1.0, offset = 0.0;
    const double mean_j = sj / n;
    const double sd_j = std::sqrt(std::max(0.0, sj2 / n - mean_j * mean_j));
    if (options.require_texture && sd_j < 0.2 * tmpl.sd) {
      result.textured = false;
      return result;
    }
    if (options.photometric_normalisation) {
      if (sd_j > 1e-3) {
        gain = tmpl.sd / sd_j;
        offset = tmpl.mean - gain * mean_j;
      }
    }
    double b[6];
    for (int m = 0; m < 6; ++m) b[m] = gain * js[m] + offset * tmpl.sum_s[m] - tmpl.sum_is[m];
    const double sum_i = tmpl.mean * n;
    const double r2 = std::max(0.0, gain * gain * sj2 + 2.0 * gain * offset * sj - 2.0 * gain * sji +
                                        n * offset * offset - 2.0 * offset * sum_i + tmpl.sum_i2);
    result.rms_grey = std::sqrt(r2 / n);
    result.residual = result.rms_grey / std::max(tmpl.sd, 1e-6);
    result.iterations = it + 1;
    double change = 0.0;
    if (translation_only) {
      const Vec2 dz = tmpl.G_inv * Vec2(b[4], b[5]);  // (5.7)
      tmpl.d = tmpl.d - tmpl.A * dz;
      change = dz.norm();
    } else {
      Eigen::Matrix<double, 6, 1> a;
      a << b[0], b[1], b[2], b[3], b[4], b[5];
      const Eigen::Matrix<double, 6, 1> z = tmpl.T_inv * a;  // (5.6)
      // Inverse composition: W <- W o W(z)^-1, with W(z): xi -> (I2 + D) xi + dd.
      Eigen::Matrix2d Az;
      Az << 1.0 + z(0), z(1), z(2), 1.0 + z(3);
      const Vec2 dz(z(4), z(5));
      if (std::abs(Az.determinant()) < 1e-6) return result;
      const Eigen::Matrix2d Az_inv = Az.inverse();
      tmpl.d = tmpl.d - tmpl.A * Az_inv * dz;
      tmpl.A = tmpl.A * Az_inv;
      change = (z.head<4>().cwiseAbs().maxCoeff()) * h + dz.norm();
    }
    if (!std::isfinite(change) || !tmpl.A.allFinite() || !tmpl.d.allFinite()) return result;
    if (change < options.epsilon) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace

bool warpInside(const cv::Mat& current, const AffineTemplate& tmpl, int window) {
  const double h = window / 2;
  const double max_x = current.cols - 1 - 1e-3, max_y = current.rows - 1 - 1e-3;
  // The warped window is a parallelogram: it is inside when its four corners are.
  for (const double cu : {-h, h}) {
    for (const double cv : {-h, h}) {
      const Vec2 corner = tmpl.A * Vec2(cu, cv) + tmpl.d;
      if (!(corner.x() >= 0.0 && corner.y() >= 0.0 && corner.x() < max_x && corner.y() < max_y)) return false;
    }
  }
  return true;
}

AffineFitResult fitAffine(const cv::Mat& current, AffineTemplate& tmpl, const AffineFitOptions& options) {
  return fitWarp(current, tmpl, options, false);
}

AffineFitResult fitTranslation(const cv::Mat& current, AffineTemplate& tmpl, const AffineFitOptions& options) {
  return fitWarp(current, tmpl, options, true);
}

}  // namespace seahold::tracking
