#pragma once
// Expected numerical outcomes of the servo laws (STYLE.md, habit 6): too few features, a
// singular interaction matrix, a point behind the camera. They come back as a Result with a
// reason and a sentence, never as NaN and never as an exception in the control loop.
#include <optional>
#include <string>
#include <utility>

namespace seahold::servo {

enum class Failure {
  none,
  too_few_points,        ///< fewer features than the law needs (e.g. < 4, R5.4)
  singular_interaction,  ///< the interaction matrix (or L_r) is rank deficient
  point_behind_camera,   ///< a non-positive depth, depth ratio or det H
  degenerate_attitude,   ///< pitch of cRd at +-90 deg: yaw and its rate are undefined
};

const char* toString(Failure reason);

/// A value, or the reason there is none.
template <class T>
struct Result {
  std::optional<T> value;
  Failure reason = Failure::none;
  std::string message;

  bool ok() const { return value.has_value(); }
  static Result success(T v) { return Result{std::move(v), Failure::none, {}}; }
  static Result failure(Failure why, std::string what) { return Result{std::nullopt, why, std::move(what)}; }
};

}  // namespace seahold::servo
