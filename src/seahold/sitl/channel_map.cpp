#include "seahold/sitl/channel_map.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "seahold/core/error.hpp"

namespace seahold::sitl {

double thrustFromPwm(int pwm_us) {
  SEAHOLD_CHECK(pwm_us >= kPwmMin && pwm_us <= kPwmMax, "thrustFromPwm: PWM outside [1100, 1900] us");
  const int d = pwm_us - kPwmNeutral;
  if (std::abs(d) <= kPwmDeadBand) return 0.0;
  const double span = kPwmMax - kPwmNeutral - kPwmDeadBand;
  return (d > 0 ? 1.0 : -1.0) * (std::abs(d) - kPwmDeadBand) / span;
}

int pwmFromThrust(double U) {
  SEAHOLD_CHECK(std::isfinite(U) && std::abs(U) <= 1.0, "pwmFromThrust: command outside [-1, 1]");
  if (U == 0.0) return kPwmNeutral;
  const double span = kPwmMax - kPwmNeutral - kPwmDeadBand;
  return kPwmNeutral + static_cast<int>(std::lround((U > 0 ? 1.0 : -1.0) * (kPwmDeadBand + std::abs(U) * span)));
}

ChannelMap::ChannelMap(std::span<const std::string> names, const std::vector<std::pair<std::string, int>>& channels,
                       const std::string& source) {
  const std::string key = "sitl.channels";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (channels.empty()) {
    if (names.size() > 32) throw InputError(source, key, "{}", "a map: the vehicle has more than 32 thrusters");
    for (std::size_t i = 0; i < names.size(); ++i) channel_of_.push_back(static_cast<int>(i));
    return;
  }
  channel_of_.assign(names.size(), -1);
  std::set<int> used;
  for (const auto& [name, channel] : channels) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw InputError(source, key + "." + name, "(unknown thruster)", "one of the vehicle's thrusters [" + list + "]");
    const auto i = static_cast<std::size_t>(it - names.begin());
    if (channel_of_[i] >= 0) throw InputError(source, key + "." + name, std::to_string(channel), "each thruster once");
    if (channel < 1 || channel > 32) throw InputError(source, key + "." + name, std::to_string(channel), "a servo channel 1..32");
    if (!used.insert(channel).second)
      throw InputError(source, key + "." + name, std::to_string(channel), "a channel no other thruster uses");
    channel_of_[i] = channel - 1;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (channel_of_[i] < 0) throw InputError(source, key + "." + names[i], "(missing)", "a channel for every thruster [" + list + "]");
}

int ChannelMap::highestChannel() const {
  return channel_of_.empty() ? 0 : *std::max_element(channel_of_.begin(), channel_of_.end()) + 1;
}

std::optional<Eigen::VectorXd> ChannelMap::commands(const ServoPacket& p) const {
  Eigen::VectorXd U(static_cast<Eigen::Index>(channel_of_.size()));
  for (std::size_t i = 0; i < channel_of_.size(); ++i) {
    const int c = channel_of_[i];
    if (c >= p.num_channels) return std::nullopt;
    const int pwm = p.pwm[static_cast<std::size_t>(c)];
    if (pwm < kPwmMin || pwm > kPwmMax) return std::nullopt;
    U[static_cast<Eigen::Index>(i)] = thrustFromPwm(pwm);
  }
  return U;
}

}  // namespace seahold::sitl
