#pragma once
// Control laws of the thesis (R5): the reduced 2 1/2 D law of the underactuated vehicle (6.26),
// the plain six-d.o.f. proportional law it replaces (6.19-6.21), the chapter 7 centre-of-gravity
// scheme (7.6-7.7), the ground-truth PID baseline (7.1) and the image-based point law (1.9, 7.4).
// Frames, the twist nu_s and the sign of the interaction matrices: interaction_matrix.hpp.
// Camera frame = body frame (A3), so W = sT_v of (6.16) is the identity and nu = nu_s.
//
// Outputs are thrust demands used directly (A1, A2): nu_r = [u v w r] for the 2 1/2 D law,
// [beta gamma] for the chapter 7 laws, each to be mapped and saturated to [-1, 1] by the
// vehicle's thruster mapping (fig. 6.1, A1). The laws compute from the image at t_k; applying
// the command one period later (R5.6, A13) is the closed loop's business.
//
// Signs (A10). With A3's axes every law below restores the vehicle. For (7.6) the printed
// factor -Z_g drives it away: the centre-of-gravity task has L = -I / Z_g (7.5), so the law
// -lambda L^+ e of (7.4) is +lambda Z_g e. A camera displaced +dx sees the features move by
// -dx / Z_g (e_x < 0); +Z_g K_p e_x = -K_p dx pushes back, -Z_g K_p e_x pushes further. Likewise
// (7.1) as printed, +K_p x, pushes with the error; the restoring law is -(K_p x + ...).
// Both printed signs remain selectable (printed_sign) to show that argument, never by default.
#include <optional>
#include <span>
#include <string>

#include "seahold/core/types.hpp"
#include "seahold/servo/interaction_matrix.hpp"
#include "seahold/servo/pid.hpp"
#include "seahold/core/result.hpp"
#include "seahold/servo/task_function.hpp"

namespace seahold::servo {

// ---------------------------------------------------------------------------------------------
// Thesis gains (R6.3, R6.4) as defaults; scenarios override them.

/// K_P = diag(6, 4, 1.2, 0, 0, 0.5), K_D = diag(6, 6, 1.2, 0, 0, 3),
/// K_I = diag(0.1, 0.2, 0.02, 0, 0, 0.01), T_s = 0.2 s (section 6.3.1).
PidOptions<6> thesisReducedGains();
/// K_p = diag(1, 2), K_d = diag(2, 2), K_i = diag(0.01, 0.01), T_s = 0.2 s (7.3.1).
PidOptions<2> thesisCogGains();
/// K_p = diag(1, 4), K_d = diag(0.4, 0.4), K_i = diag(0.01, 0.02), T_s = 0.2 s (7.1).
PidOptions<2> thesisGroundTruthGains();

// ---------------------------------------------------------------------------------------------
// (a) Reduced 2 1/2 D law (6.26).

/// nu_r = -lambda L_r^+ term, with term = K_P e + K_D e_dot + K_I int e from a Pid<6> (6.26).
Vec4 reducedLaw(const Mat46& L_r_pinv, const Vec6& pid_term, double lambda = 1.0);

struct ReducedLawOptions {
  double lambda = 1.0;  ///< A2
  PidOptions<6> pid = thesisReducedGains();
  double rcond = 1e-10;  ///< rank test of L_r (smallest over largest singular value)
  std::optional<std::string> validate() const;
};

struct ReducedCommand {
  Vec4 nu_r = Vec4::Zero();  ///< thrust demand [u v w r] (A1)
  Mat64 L_r = Mat64::Zero();  ///< L J_r (6.25)
  PidOutput<6> pid;           ///< e, e_dot, integral and the PID term of this sample
};

/// The 2 1/2 D controller of section 6.2: task -> L_r = L J_r -> L_r^+ -> PID -> nu_r.
/// A rank-deficient L_r fails with singular_interaction and leaves the PID state untouched.
class ReducedTwoHalfDController {
 public:
  explicit ReducedTwoHalfDController(ReducedLawOptions options = {});
  core::Result<ReducedCommand> update(const TwoHalfDTask& task);
  void reset() { pid_.reset(); }
  const ReducedLawOptions& options() const { return options_; }

 private:
  ReducedLawOptions options_;
  Pid6 pid_;
};

// ---------------------------------------------------------------------------------------------
// (b) Six-d.o.f. proportional law (6.19-6.21).

struct SixDofCommand {
  Vec6 nu = Vec6::Zero();    ///< [u v w p q r], the full camera (= body) twist demand
  Vec2 pq = Vec2::Zero();    ///< its roll and pitch rates, which ANGUS cannot apply (6.2.1)
  Vec4 nu_r = Vec4::Zero();  ///< J_r^T nu: what remains when p and q are dropped
};

/// nu = -lambda W^-1 L^-1 K e with W = I (6.19, 6.20), K diagonal (K = I in the thesis).
/// For the thesis task L^-1 = [L_v^-1, -L_v^-1 L_vw L_w^-1; 0, L_w^-1] and L_w^-1 Omega l = Omega l
/// (6.21), so the rotational part is -lambda K_w Omega l. Fails with singular_interaction when L
/// is not invertible (always so for the tilt-compensated task, whose roll and pitch rows are zero).
core::Result<SixDofCommand> proportionalLaw(const TwoHalfDTask& task, const Vec6& K = Vec6::Ones(), double lambda = 1.0);

// ---------------------------------------------------------------------------------------------
// (c) Chapter 7 centre-of-gravity scheme (7.5-7.7).

struct CentresOfGravity {
  Vec2 s_g = Vec2::Zero();       ///< mean of the current features, normalised (A7)
  Vec2 s_g_star = Vec2::Zero();  ///< mean of the same features in the desired image
  int count = 0;                 ///< features used
};

/// Centres of gravity of matched feature sets: s[i] and s_star[i] are the same feature; lost
/// features must already be removed from both (R5.4). Fails with too_few_points below
/// min_points (4 in the thesis). Precondition: s.size() == s_star.size().
core::Result<CentresOfGravity> centresOfGravity(std::span<const Vec2> s, std::span<const Vec2> s_star, int min_points = 4);

struct CogLawOptions {
  PidOptions<2> pid = thesisCogGains();
  double Z_g_star = 1.1;  ///< m, depth of the centre of gravity at the start (7.3.1)
  double lambda = 1.0;    ///< A2
  int min_points = 4;     ///< R5.4
  bool printed_sign = false;  ///< true reproduces (7.6) as printed (-Z_g), which drives the vehicle away (A10)
  std::optional<std::string> validate() const;
};

struct CogCommand {
  Vec2 beta_gamma = Vec2::Zero();  ///< surge and sway thrust demands (7.6), before saturation
  double Z_g = 0.0;                ///< m, Z_g* det H (7.7)
  PidOutput<2> pid;
};

/// [beta gamma] = +lambda Z_g (K_p e + K_d e_dot + K_i int e), e = s_g - s_g* (7.6 with the
/// restoring sign of A10), Z_g = Z_g* det H (7.7).
class CogController {
 public:
  explicit CogController(CogLawOptions options = {});
  /// Fails with point_behind_camera when det H <= 0.
  core::Result<CogCommand> update(const Vec2& s_g, const Vec2& s_g_star, double det_H);
  /// From matched feature sets; fails with too_few_points below min_points (PID untouched).
  core::Result<CogCommand> update(std::span<const Vec2> s, std::span<const Vec2> s_star, double det_H);
  void reset() { pid_.reset(); }

 private:
  CogLawOptions options_;
  Pid2 pid_;
};

// ---------------------------------------------------------------------------------------------
// (d) Ground-truth PID (7.1).

struct GroundTruthOptions {
  PidOptions<2> pid = thesisGroundTruthGains();
  bool printed_sign = false;  ///< true reproduces (7.1) as printed (+K_p x), which drives the vehicle away (A10)
  std::optional<std::string> validate() const { return pid.validate(); }
};

/// [beta gamma] = -(K_p x + K_d x_dot + K_i int x) on the true position error x (m, from the
/// station) and velocity x_dot (m/s), surge and sway (7.1 with the restoring sign of A10).
class GroundTruthController {
 public:
  explicit GroundTruthController(GroundTruthOptions options = {});
  Vec2 update(const Vec2& position_error, const Vec2& velocity);
  void reset() { pid_.reset(); }

 private:
  GroundTruthOptions options_;
  Pid2 pid_;
};

// ---------------------------------------------------------------------------------------------
// (e) Image-based point law (1.9, 7.4).

struct ImageBasedOptions {
  double lambda = 1.0;   ///< A2
  int min_points = 4;    ///< four points, no three collinear (1.1.1)
  double rcond = 1e-10;  ///< rank test of the stacked L (smallest over largest singular value)
  std::optional<std::string> validate() const;
};

struct ImageBasedCommand {
  Vec6 T_c = Vec6::Zero();  ///< camera twist demand [v; w] in C
  MatX6 L;                  ///< stacked (7.3)
  Eigen::VectorXd e;        ///< s - s* (1.6), stacked
};

/// T_c = -lambda L^+ e with e = s - s* and L the stacked (7.3) at depths Z (1.9, 7.4). Fails with
/// too_few_points below min_points, point_behind_camera for a depth <= 0, and
/// singular_interaction when L has rank below 6. Precondition: equal sizes.
core::Result<ImageBasedCommand> imageBasedLaw(std::span<const Vec2> s, std::span<const Vec2> s_star,
                                        std::span<const double> Z, const ImageBasedOptions& options = {});

}  // namespace seahold::servo
