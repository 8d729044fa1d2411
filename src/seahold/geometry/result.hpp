#pragma once
// Outcome of a two-view estimation: a value, or the reason there is none.
//
// Degenerate input (too few points, collinear points, a singular matrix, non-finite numbers) is
// an expected outcome of numerical code, not an error (STYLE.md, habit 6): functions of
// seahold::geometry return a Result<T> that holds either the value or a GeometryFailure with a
// one-line message. The accessors mirror std::optional (has_value, value, operator bool, *, ->),
// so callers read it as one; a failure never carries NaN.
#include <string_view>
#include <utility>

#include "seahold/core/error.hpp"

namespace seahold::geometry {

enum class GeometryFailure {
  None,                     ///< success
  TooFewPoints,             ///< fewer correspondences than the minimal set
  NonFiniteInput,           ///< a NaN or infinite co-ordinate or matrix entry
  DegenerateConfiguration,  ///< the linear system has more than one solution (collinear, coincident points, planar scene for F, ...)
  SingularMatrix,           ///< the estimate (or the given matrix) is singular
  NoValidSolution,          ///< no candidate puts every point in front of both cameras
  TooFewInliers,            ///< a robust fit found fewer inliers than asked for
};

/// Short name of a failure, e.g. "degenerate_configuration".
std::string_view toString(GeometryFailure failure);

template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)), has_value_(true) {}  // NOLINT: implicit, like optional
  static Result failed(GeometryFailure failure, std::string_view message) {
    SEAHOLD_CHECK(failure != GeometryFailure::None, "a failed Result needs a reason");
    Result r;
    r.failure_ = failure;
    r.message_ = message;
    return r;
  }

  bool has_value() const { return has_value_; }
  explicit operator bool() const { return has_value_; }
  const T& value() const {
    SEAHOLD_CHECK(has_value_, "Result::value() on a failure");
    return value_;
  }
  T& value() {
    SEAHOLD_CHECK(has_value_, "Result::value() on a failure");
    return value_;
  }
  const T& operator*() const { return value(); }
  T& operator*() { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  GeometryFailure failure() const { return failure_; }
  /// Empty on success; a static sentence naming what went wrong otherwise.
  std::string_view message() const { return message_; }

 private:
  Result() = default;
  T value_{};
  bool has_value_ = false;
  GeometryFailure failure_ = GeometryFailure::None;
  std::string_view message_;
};

}  // namespace seahold::geometry
