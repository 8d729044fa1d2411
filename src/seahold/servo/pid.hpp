#pragma once
// Vectorial PID of (6.26), (7.1) and (7.6), discretised as A13 states:
//     integral_k = sum_{j <= k} e_j T_s
//     e_dot_k    = (e_k - e_{k-1}) / T_s,   e_dot_0 = 0 (no previous sample)
//     term_k     = K_P e_k + K_D e_dot_k + K_I integral_k
// with diagonal gains given as vectors. Optional anti-windup (off by default, as in the
// reproduction): each integral component is clamped to [-limit_i, limit_i] after the sum.
// N is the dimension of the task: 6 for the 2 1/2 D task, 2 for the chapter 7 schemes.
// The term is returned without the interaction-matrix factor; the control laws apply it.
#include <optional>
#include <string>

#include <Eigen/Core>

namespace seahold::servo {

template <int N>
struct PidOptions {
  using Vec = Eigen::Matrix<double, N, 1>;
  Vec K_P = Vec::Zero();  ///< proportional gains, diagonal of K_P
  Vec K_D = Vec::Zero();  ///< derivative gains, s
  Vec K_I = Vec::Zero();  ///< integral gains, 1/s
  double T_s = 0.2;       ///< s, control period (R5.6)
  std::optional<Vec> integral_limit;  ///< anti-windup bound on |integral_i| (units of e times s); none by default

  /// Empty when valid, else a sentence naming what is wrong.
  std::optional<std::string> validate() const;
};

template <int N>
struct PidOutput {
  using Vec = Eigen::Matrix<double, N, 1>;
  Vec term = Vec::Zero();      ///< K_P e + K_D e_dot + K_I integral
  Vec e = Vec::Zero();         ///< this sample
  Vec e_dot = Vec::Zero();     ///< derivative used (differenced or given)
  Vec integral = Vec::Zero();  ///< sum e_j T_s after this sample (clamped if asked)
};

template <int N>
class Pid {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  /// Precondition: options.validate() is empty (checked).
  explicit Pid(PidOptions<N> options);

  /// One sample; e_dot by the backward difference of A13.
  PidOutput<N> update(const Vec& e);
  /// One sample with a measured derivative (the ground-truth PID (7.1) uses the true velocity).
  PidOutput<N> update(const Vec& e, const Vec& e_dot);
  /// Forget the integral and the previous sample.
  void reset();

  const PidOptions<N>& options() const { return options_; }
  const Vec& integral() const { return integral_; }
  bool started() const { return started_; }

 private:
  PidOptions<N> options_;
  Vec integral_ = Vec::Zero();
  Vec previous_ = Vec::Zero();
  bool started_ = false;
};

extern template struct PidOptions<2>;
extern template struct PidOptions<6>;
extern template class Pid<2>;
extern template class Pid<6>;

using Pid2 = Pid<2>;
using Pid6 = Pid<6>;

}  // namespace seahold::servo
