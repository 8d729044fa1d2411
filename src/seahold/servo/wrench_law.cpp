#include "seahold/servo/wrench_law.hpp"

#include <Eigen/LU>

#include "seahold/core/error.hpp"

namespace seahold::servo {

std::optional<std::string> WrenchLawOptions::validate() const {
  if (auto bad = pid.validate()) return bad;
  if (!feed_forward.allFinite()) return "the feed-forward wrench must be finite";
  return std::nullopt;
}

FullyActuatedTwoHalfDController::FullyActuatedTwoHalfDController(WrenchLawOptions options)
    : options_(std::move(options)), pid_(options_.pid) {
  const auto bad = options_.validate();
  SEAHOLD_CHECK(!bad, "invalid wrench-law options: " + bad.value_or(""));
}

core::Result<WrenchCommand> FullyActuatedTwoHalfDController::update(const TwoHalfDTask& task) {
  const Eigen::FullPivLU<Mat6> lu(task.L);
  if (!lu.isInvertible()) return core::fail(core::Failure::SingularInteraction, "L is not invertible");
  WrenchCommand cmd;
  cmd.delta = lu.solve(task.e);
  cmd.pid = pid_.update(cmd.delta);
  cmd.tau = -cmd.pid.term + options_.feed_forward;
  return cmd;
}

}  // namespace seahold::servo
