#pragma once
// Servo channels -> thruster commands.
//
// A vehicle's thrusters are named (for the ANGUS 003 files: port, starboard, gamma, alpha, the
// order of U in vehicle_model.hpp); the scenario's `sitl.channels` maps each name to a PWM
// channel 1..32 of ArduPilot's servo packet. Empty, thruster i takes channel i + 1 (ArduSub's
// motor order: MOTn on SERVOn). A map must name every thruster exactly once, on distinct
// channels; nothing here knows the thruster count, so a vehicle with N thrusters needs only its
// names.
//
// The thruster curve (the Blue Robotics T200 ESC's convention, which ArduSub's MOT_PWM_MIN/MAX
// defaults of 1100/1900 us assume): neutral at 1500 us with a dead band of +-25 us, then linear
// to full thrust at the ends,
//   U = sign(d) (|d| - 25) / (400 - 25),  d = pwm - 1500,  |d| > 25;   U = 0 otherwise,
// so 1100 us -> -1, 1475..1525 us -> 0, 1900 us -> +1. A PWM outside [1100, 1900] us on a mapped
// channel is out of range (the packet is refused, not clipped).
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "seahold/sitl/json_backend.hpp"

namespace seahold::sitl {

inline constexpr int kPwmMin = 1100, kPwmMax = 1900, kPwmNeutral = 1500, kPwmDeadBand = 25;

/// The thruster curve above: a PWM in [1100, 1900] us to a command in [-1, 1].
double thrustFromPwm(int pwm_us);
/// Its inverse on the driven part: a command in [-1, 1] (0 gives 1500 us), rounded to 1 us.
int pwmFromThrust(double U);

class ChannelMap {
 public:
  /// channels: (thruster name, channel 1..32) in any order; empty for the default order.
  /// Throws InputError (key "sitl.channels") for an unknown or missing thruster name, a repeated
  /// name or channel, or a channel outside 1..32.
  ChannelMap(std::span<const std::string> thruster_names, const std::vector<std::pair<std::string, int>>& channels,
             const std::string& source = "scenario");
  /// The 0-based channel of each thruster, in the vehicle's order.
  const std::vector<int>& channelOf() const { return channel_of_; }
  int highestChannel() const;  ///< 1-based
  /// The thruster commands of a packet, or nullopt when a mapped channel is missing from the
  /// packet (a 16-channel packet and a channel above 16) or its PWM is out of range.
  std::optional<Eigen::VectorXd> commands(const ServoPacket& p) const;

 private:
  std::vector<int> channel_of_;
};

}  // namespace seahold::sitl
