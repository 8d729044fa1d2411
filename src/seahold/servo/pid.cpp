#include "seahold/servo/pid.hpp"

#include <cmath>
#include <utility>

#include "seahold/core/error.hpp"

namespace seahold::servo {

template <int N>
std::optional<std::string> PidOptions<N>::validate() const {
  if (!(T_s > 0.0) || !std::isfinite(T_s)) return "T_s must be a positive finite period in seconds";
  if (!K_P.allFinite() || !K_D.allFinite() || !K_I.allFinite()) return "PID gains must be finite";
  if ((K_P.array() < 0.0).any() || (K_D.array() < 0.0).any() || (K_I.array() < 0.0).any()) {
    return "PID gains must be non-negative (the diagonal of a positive matrix)";
  }
  if (integral_limit && !(integral_limit->array() > 0.0).all()) return "integral_limit must be positive in every component";
  return std::nullopt;
}

template <int N>
Pid<N>::Pid(PidOptions<N> options) : options_(std::move(options)) {
  const auto invalid = options_.validate();
  SEAHOLD_CHECK(!invalid, invalid.value_or(""));
}

template <int N>
PidOutput<N> Pid<N>::update(const Vec& e) {
  const Vec e_dot = started_ ? Vec((e - previous_) / options_.T_s) : Vec(Vec::Zero());
  return update(e, e_dot);
}

template <int N>
PidOutput<N> Pid<N>::update(const Vec& e, const Vec& e_dot) {
  integral_ += e * options_.T_s;
  if (options_.integral_limit) integral_ = integral_.cwiseMax(-*options_.integral_limit).cwiseMin(*options_.integral_limit);
  previous_ = e;
  started_ = true;
  PidOutput<N> out;
  out.e = e;
  out.e_dot = e_dot;
  out.integral = integral_;
  out.term = options_.K_P.cwiseProduct(e) + options_.K_D.cwiseProduct(e_dot) + options_.K_I.cwiseProduct(integral_);
  return out;
}

template <int N>
void Pid<N>::reset() {
  integral_.setZero();
  previous_.setZero();
  started_ = false;
}

template struct PidOptions<2>;
template struct PidOptions<6>;
template class Pid<2>;
template class Pid<6>;

}  // namespace seahold::servo
