#pragma once
// A first-order Gauss-Markov (Ornstein-Uhlenbeck) process x with mean m, time constant tau and
// stationary standard deviation s:  dx = -(x - m)/tau dt + s sqrt(2/tau) dW.
// It is stepped with its exact discretisation over any interval dt,
//
//   x <- m + e^(-dt/tau) (x - m) + s sqrt(1 - e^(-2 dt/tau)) N(0, 1),
//
// so its statistics (mean m, variance s^2, autocorrelation e^(-|tau'|/tau)) do not depend on the
// step. (UUV Simulator's current plugin relaxes towards zero instead of the mean and does not
// scale its noise by the step, so its statistics change with the simulation's step.) Optional
// limits clip the state after each step; limits far outside m +- 3 s leave the statistics as
// above, closer ones pile the clipped mass on the limit.
#include <limits>
#include <optional>
#include <string>

#include "seahold/core/random.hpp"

namespace seahold::environment {

struct GaussMarkovOptions {
  double mean = 0.0;
  double tau_s = 60.0;  ///< time constant, s (> 0)
  double sd = 0.0;      ///< stationary standard deviation (>= 0; 0: the constant mean)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// Empty when valid, else a sentence naming the field and its value.
  std::optional<std::string> validate() const;
};

class GaussMarkov {
 public:
  /// Starts at a draw from the stationary distribution (clipped), so that a run has the same
  /// statistics from t = 0. Precondition: options.validate() is empty.
  GaussMarkov(const GaussMarkovOptions& options, Rng& rng);
  /// Advances by dt >= 0 seconds and returns the new value.
  double step(double dt, Rng& rng);
  double value() const { return x_; }
  const GaussMarkovOptions& options() const { return o_; }

 private:
  GaussMarkovOptions o_;
  double x_;
};

}  // namespace seahold::environment
