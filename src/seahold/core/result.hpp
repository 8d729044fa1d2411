#pragma once
// Outcome of a computation that can legitimately fail: a value, or the reason there is none.
//
// Degenerate input (too few points, a singular matrix, a point behind the camera, a state that
// became non-finite) is an expected outcome of numerical code, not an error (STYLE.md, habit 6):
// such functions return a core::Result<T> holding either the value or a core::Error (a Failure
// and a one-line message). The accessors follow std::expected (has_value, operator bool,
// value, *, ->, error), plus failure() and message(); a failure never carries NaN.
//
//   Result<double> f() { if (bad) return core::fail(Failure::SingularMatrix, "..."); return 2.0; }
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "seahold/core/error.hpp"

namespace seahold::core {

enum class Failure {
  TooFewPoints,             ///< fewer correspondences or features than the method needs (e.g. < 4, R5.4)
  NonFiniteInput,           ///< a NaN or infinite co-ordinate, matrix entry or state on entry
  DegenerateConfiguration,  ///< the linear system has more than one solution (collinear, coincident points, ...)
  SingularMatrix,           ///< the estimate (or the given matrix) is singular
  NoValidSolution,          ///< no candidate puts every point in front of both cameras
  TooFewInliers,            ///< a robust fit found fewer inliers than asked for
  SingularInteraction,      ///< the interaction matrix (or L_r) is rank deficient
  PointBehindCamera,        ///< a non-positive depth, depth ratio or det H
  DegenerateAttitude,       ///< pitch at +-90 deg: yaw and its rate are undefined
  NonFiniteState,           ///< an integration step produced a NaN or infinite state
  EulerSingularity,         ///< an integration step took theta to within 1e-6 rad of +-pi/2
  LimitReached,             ///< a rig axis reached an end limit
  ModelFailed,              ///< the vehicle model's integration failed inside the rig emulation
};

/// Short name of a failure, e.g. "degenerate_configuration".
std::string_view toString(Failure failure);

/// The reason a Result holds no value.
struct Error {
  Failure failure;
  std::string message;  ///< one sentence naming what went wrong
};

/// A failed Result of any type: `return core::fail(Failure::TooFewPoints, "3 points, need 4");`
inline Error fail(Failure failure, std::string message) { return Error{failure, std::move(message)}; }

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit, like expected
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit, like unexpected
  static Result failed(Failure failure, std::string_view message) { return Error{failure, std::string(message)}; }

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  const T& value() const {
    SEAHOLD_CHECK(has_value(), "Result::value() on a failure");
    return std::get<0>(v_);
  }
  T& value() {
    SEAHOLD_CHECK(has_value(), "Result::value() on a failure");
    return std::get<0>(v_);
  }
  const T& operator*() const { return value(); }
  T& operator*() { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  /// Precondition: !has_value() (checked).
  const Error& error() const {
    SEAHOLD_CHECK(!has_value(), "Result::error() on a value");
    return std::get<1>(v_);
  }
  Failure failure() const { return error().failure; }
  /// Empty on success; the sentence naming what went wrong otherwise.
  std::string_view message() const { return has_value() ? std::string_view() : std::string_view(error().message); }

 private:
  std::variant<T, Error> v_;
};

/// A value-less outcome: success, or the reason of the failure.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit, like unexpected
  static Result failed(Failure failure, std::string_view message) { return Error{failure, std::string(message)}; }

  bool has_value() const { return ok_; }
  explicit operator bool() const { return ok_; }
  void value() const { SEAHOLD_CHECK(ok_, "Result::value() on a failure"); }
  const Error& error() const {
    SEAHOLD_CHECK(!ok_, "Result::error() on a value");
    return error_;
  }
  Failure failure() const { return error().failure; }
  std::string_view message() const { return ok_ ? std::string_view() : std::string_view(error_.message); }

 private:
  Error error_{Failure::NoValidSolution, {}};
  bool ok_ = true;
};

}  // namespace seahold::core
