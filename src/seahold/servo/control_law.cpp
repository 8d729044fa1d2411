#include "seahold/servo/control_law.hpp"

#include <cmath>
#include <utility>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "seahold/core/error.hpp"

namespace seahold::servo {

namespace {

template <class Options>
void checkValid(const Options& options) {
  const auto invalid = options.validate();
  SEAHOLD_CHECK(!invalid, invalid.value_or(""));
}

std::optional<std::string> checkLambda(double lambda) {
  if (!(lambda > 0.0) || !std::isfinite(lambda)) return "lambda must be a positive finite scalar";
  return std::nullopt;
}

}  // namespace

PidOptions<6> thesisReducedGains() {
  PidOptions<6> o;
  o.K_P << 6.0, 4.0, 1.2, 0.0, 0.0, 0.5;
  o.K_D << 6.0, 6.0, 1.2, 0.0, 0.0, 3.0;
  o.K_I << 0.1, 0.2, 0.02, 0.0, 0.0, 0.01;
  o.T_s = 0.2;
  return o;
}

PidOptions<2> thesisCogGains() {
  PidOptions<2> o;
  o.K_P << 1.0, 2.0;
  o.K_D << 2.0, 2.0;
  o.K_I << 0.01, 0.01;
  o.T_s = 0.2;
  return o;
}

PidOptions<2> thesisGroundTruthGains() {
  PidOptions<2> o;
  o.K_P << 1.0, 4.0;
  o.K_D << 0.4, 0.4;
  o.K_I << 0.01, 0.02;
  o.T_s = 0.2;
  return o;
}

// ---------------------------------------------------------------------------------------------

Vec4 reducedLaw(const Mat46& L_r_pinv, const Vec6& pid_term, double lambda) {
  return -lambda * L_r_pinv * pid_term;  // (6.26)
}

std::optional<std::string> ReducedLawOptions::validate() const {
  if (auto bad = checkLambda(lambda)) return bad;
  if (!(rcond > 0.0 && rcond < 1.0)) return "rcond must lie in (0, 1)";
  return pid.validate();
}

ReducedTwoHalfDController::ReducedTwoHalfDController(ReducedLawOptions options)
    : options_(std::move(options)), pid_(options_.pid) {
  checkValid(options_);
}

core::Result<ReducedCommand> ReducedTwoHalfDController::update(const TwoHalfDTask& task) {
  ReducedCommand cmd;
  cmd.L_r = reducedInteraction(task.L);
  const std::optional<Mat46> pinv = reducedPseudoInverse(cmd.L_r, options_.rcond);
  if (!pinv) return core::fail(core::Failure::SingularInteraction, "L_r has rank below 4");
  cmd.pid = pid_.update(task.e);
  cmd.nu_r = reducedLaw(*pinv, cmd.pid.term, options_.lambda);
  return cmd;
}

// ---------------------------------------------------------------------------------------------

core::Result<SixDofCommand> proportionalLaw(const TwoHalfDTask& task, const Vec6& K, double lambda) {
  const Eigen::FullPivLU<Mat6> lu(task.L);
  if (!lu.isInvertible()) return core::fail(core::Failure::SingularInteraction, "L is not invertible");
  SixDofCommand cmd;
  cmd.nu = -lambda * lu.solve(K.cwiseProduct(task.e));  // (6.19), W = I
  cmd.pq = cmd.nu.segment<2>(3);
  cmd.nu_r = reductionMatrix().transpose() * cmd.nu;
  return cmd;
}

// ---------------------------------------------------------------------------------------------

core::Result<CentresOfGravity> centresOfGravity(std::span<const Vec2> s, std::span<const Vec2> s_star, int min_points) {
  SEAHOLD_CHECK(s.size() == s_star.size(), "current and desired feature sets must match one to one");
  if (static_cast<int>(s.size()) < min_points || s.empty()) {
    return core::fail(core::Failure::TooFewPoints,
                                             std::to_string(s.size()) + " features, need " + std::to_string(min_points));
  }
  CentresOfGravity g;
  for (std::size_t i = 0; i < s.size(); ++i) {
    g.s_g += s[i];
    g.s_g_star += s_star[i];
  }
  g.count = static_cast<int>(s.size());
  g.s_g /= g.count;
  g.s_g_star /= g.count;
  return g;
}

std::optional<std::string> CogLawOptions::validate() const {
  if (auto bad = checkLambda(lambda)) return bad;
  if (!(Z_g_star > 0.0) || !std::isfinite(Z_g_star)) return "Z_g_star must be a positive finite depth in metres";
  if (min_points < 1) return "min_points must be at least 1";
  return pid.validate();
}

CogController::CogController(CogLawOptions options) : options_(std::move(options)), pid_(options_.pid) {
  checkValid(options_);
}

core::Result<CogCommand> CogController::update(const Vec2& s_g, const Vec2& s_g_star, double det_H) {
  if (!(det_H > 0.0) || !std::isfinite(det_H)) {
    return core::fail(core::Failure::PointBehindCamera, "det H is not positive");
  }
  CogCommand cmd;
  cmd.Z_g = options_.Z_g_star * det_H;  // (7.7)
  cmd.pid = pid_.update(s_g - s_g_star);
  // -lambda L^+ with L = -I / Z_g (7.5) is +lambda Z_g (A10); the printed (7.6) has -Z_g.
  const double sign = options_.printed_sign ? -1.0 : 1.0;
  cmd.beta_gamma = sign * options_.lambda * cmd.Z_g * cmd.pid.term;  // (7.6)
  return cmd;
}

core::Result<CogCommand> CogController::update(std::span<const Vec2> s, std::span<const Vec2> s_star, double det_H) {
  const core::Result<CentresOfGravity> g = centresOfGravity(s, s_star, options_.min_points);
  if (!g) return g.error();
  return update(g->s_g, g->s_g_star, det_H);
}

// ---------------------------------------------------------------------------------------------

GroundTruthController::GroundTruthController(GroundTruthOptions options)
    : options_(std::move(options)), pid_(options_.pid) {
  checkValid(options_);
}

Vec2 GroundTruthController::update(const Vec2& position_error, const Vec2& velocity) {
  const PidOutput<2> out = pid_.update(position_error, velocity);
  return options_.printed_sign ? Vec2(out.term) : Vec2(-out.term);  // (7.1), restoring sign (A10)
}

// ---------------------------------------------------------------------------------------------

std::optional<std::string> ImageBasedOptions::validate() const {
  if (auto bad = checkLambda(lambda)) return bad;
  if (min_points < 3) return "min_points must be at least 3 (six rows for six d.o.f.)";
  if (!(rcond > 0.0 && rcond < 1.0)) return "rcond must lie in (0, 1)";
  return std::nullopt;
}

core::Result<ImageBasedCommand> imageBasedLaw(std::span<const Vec2> s, std::span<const Vec2> s_star,
                                        std::span<const double> Z, const ImageBasedOptions& options) {
  checkValid(options);
  SEAHOLD_CHECK(s.size() == s_star.size() && s.size() == Z.size(), "one desired point and one depth per point");
  if (static_cast<int>(s.size()) < options.min_points) {
    return core::fail(core::Failure::TooFewPoints,
                      std::to_string(s.size()) + " points, need " + std::to_string(options.min_points));
  }
  for (double z : Z) {
    if (!(z > 0.0) || !std::isfinite(z)) return core::fail(core::Failure::PointBehindCamera, "a point has no positive depth");
  }
  ImageBasedCommand cmd;
  cmd.L = stackedPointInteraction(s, Z);
  cmd.e.resize(cmd.L.rows());
  for (std::size_t i = 0; i < s.size(); ++i) cmd.e.segment<2>(2 * static_cast<Eigen::Index>(i)) = s[i] - s_star[i];
  const Eigen::JacobiSVD<MatX6> svd(cmd.L, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vec6 sigma = svd.singularValues();
  if (!(sigma[0] > 0.0) || sigma[5] < options.rcond * sigma[0]) {
    return core::fail(core::Failure::SingularInteraction, "stacked L has rank below 6");
  }
  cmd.T_c = -options.lambda * svd.solve(cmd.e);  // (1.9), (7.4): L^+ e by least squares
  return cmd;
}

}  // namespace seahold::servo
