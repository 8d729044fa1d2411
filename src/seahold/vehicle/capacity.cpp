#include "seahold/vehicle/capacity.hpp"

#include <cmath>

#include <Eigen/QR>

namespace seahold::vehicle {

namespace {

// Residual nu_dot at rest for x = [phi, theta, port, starboard, gamma, alpha].
Vec6 residual(const VehicleModel& model, const Vec3& Vc_W, double psi, const Vec6& x) {
  Vec6 eta = Vec6::Zero();
  eta[3] = x[0];
  eta[4] = x[1];
  eta[5] = psi;
  return model.nuDot(eta, Vec6::Zero(), Vc_W, x.tail<4>());
}

}  // namespace

std::optional<HoldEquilibrium> holdEquilibrium(const VehicleModel& model, const Vec3& Vc_W, double psi,
                                               const HoldOptions& options) {
  Vec6 x = Vec6::Zero();
  Vec6 r = residual(model, Vc_W, psi, x);
  const double step = 1e-7;
  for (int it = 0; it <= options.max_iterations; ++it) {
    const double err = r.cwiseAbs().maxCoeff();
    if (!std::isfinite(err)) return std::nullopt;
    if (err < options.tolerance) {
      HoldEquilibrium eq{x[0], x[1], x.tail<4>(), err, it};
      return eq;
    }
    if (it == options.max_iterations) break;
    Mat6 J_r_x;
    for (int j = 0; j < 6; ++j) {
      Vec6 xp = x, xm = x;
      xp[j] += step;
      xm[j] -= step;
      J_r_x.col(j) = (residual(model, Vc_W, psi, xp) - residual(model, Vc_W, psi, xm)) / (2.0 * step);
    }
    // Minimum-norm Gauss-Newton step: the inputs a model ignores stay at zero.
    Eigen::CompleteOrthogonalDecomposition<Mat6> cod(J_r_x);
    cod.setThreshold(1e-10);
    const Vec6 dx = -cod.solve(r);
    // Backtracking: the |U| terms make r piecewise smooth, so a full step can overshoot a kink.
    double t = 1.0;
    Vec6 x_new = x + dx;
    Vec6 r_new = residual(model, Vc_W, psi, x_new);
    while (!(r_new.norm() < r.norm()) && t > 1e-6) {
      t *= 0.5;
      x_new = x + t * dx;
      r_new = residual(model, Vc_W, psi, x_new);
    }
    if (!(r_new.norm() < r.norm())) return std::nullopt;
    x = x_new;
    r = r_new;
    if (std::abs(x[1]) > 1.5) return std::nullopt;  // the pitch would approach pi/2
  }
  return std::nullopt;
}

namespace {

AxisCapacity axisCapacity(const VehicleModel& model, const Vec3& direction, const CapacityOptions& o) {
  const auto held = [&](double s) -> std::optional<HoldEquilibrium> {
    auto eq = holdEquilibrium(model, s * direction, 0.0, o.hold);
    if (eq && eq->U.cwiseAbs().maxCoeff() <= o.input_limit) return eq;
    return std::nullopt;
  };
  AxisCapacity out;
  if (auto eq = held(o.max_speed)) {
    out.speed = o.max_speed;
    out.at_limit = *eq;
    return out;
  }
  double lo = 0.0, hi = o.max_speed;
  HoldEquilibrium best;
  if (auto eq = held(0.0)) best = *eq;
  while (hi - lo > o.resolution) {
    const double mid = 0.5 * (lo + hi);
    if (auto eq = held(mid)) {
      lo = mid;
      best = *eq;
    } else {
      hi = mid;
    }
  }
  out.speed = lo;
  out.limited = true;
  out.at_limit = best;
  Eigen::Index k = 0;
  best.U.cwiseAbs().maxCoeff(&k);
  out.limiting_input = static_cast<int>(k);
  return out;
}

}  // namespace

CurrentCapacity currentCapacity(const VehicleModel& model, const CapacityOptions& options) {
  CurrentCapacity c;
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = Vec3::Unit(i);
    c.negative[i] = axisCapacity(model, -e, options);
    c.positive[i] = axisCapacity(model, e, options);
  }
  return c;
}

}  // namespace seahold::vehicle
