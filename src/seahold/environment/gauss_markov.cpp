#include "seahold/environment/gauss_markov.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace seahold::environment {

std::optional<std::string> GaussMarkovOptions::validate() const {
  if (!std::isfinite(mean)) return fmt::format("mean {} is not a finite number", mean);
  if (!(tau_s > 0.0) || !std::isfinite(tau_s)) return fmt::format("tau_s {} is not a positive time constant", tau_s);
  if (!(sd >= 0.0) || !std::isfinite(sd)) return fmt::format("sd {} is not a non-negative deviation", sd);
  if (std::isnan(min) || std::isnan(max) || !(min <= max)) return fmt::format("min {} is above max {}", min, max);
  if (mean < min || mean > max) return fmt::format("mean {} is outside [min {}, max {}]", mean, min, max);
  return std::nullopt;
}

GaussMarkov::GaussMarkov(const GaussMarkovOptions& options, Rng& rng)
    : o_(options), x_(std::clamp(options.mean + options.sd * rng.normal(), options.min, options.max)) {}

double GaussMarkov::step(double dt, Rng& rng) {
  const double a = std::exp(-dt / o_.tau_s);
  const double noise = o_.sd > 0.0 ? o_.sd * std::sqrt(1.0 - a * a) * rng.normal() : 0.0;
  x_ = std::clamp(o_.mean + a * (x_ - o_.mean) + noise, o_.min, o_.max);
  return x_;
}

}  // namespace seahold::environment
