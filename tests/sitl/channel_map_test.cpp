#include "seahold/sitl/channel_map.hpp"

#include <gtest/gtest.h>

#include "seahold/core/error.hpp"

namespace seahold::sitl {
namespace {

const std::vector<std::string> kNames = {"port", "starboard", "gamma", "alpha"};

TEST(ThrusterCurve, EndsNeutralAndDeadBand) {
  EXPECT_DOUBLE_EQ(thrustFromPwm(1100), -1.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1900), 1.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1500), 0.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1475), 0.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1525), 0.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1526), 1.0 / 375.0);
  EXPECT_DOUBLE_EQ(thrustFromPwm(1712), (212.0 - 25.0) / 375.0);
}

TEST(ThrusterCurve, OddMonotonicAndInvertedByPwmFromThrust) {
  for (int pwm = 1100; pwm < 1900; ++pwm) {
    EXPECT_LE(thrustFromPwm(pwm), thrustFromPwm(pwm + 1));
    EXPECT_DOUBLE_EQ(thrustFromPwm(pwm), -thrustFromPwm(3000 - pwm));
    if (std::abs(pwm - 1500) > 25) EXPECT_EQ(pwmFromThrust(thrustFromPwm(pwm)), pwm);
  }
  EXPECT_EQ(pwmFromThrust(0.0), 1500);
}

TEST(ChannelMap, DefaultIsVehicleOrderOnChannelsOneToN) {
  const ChannelMap m(kNames, {});
  EXPECT_EQ(m.channelOf(), (std::vector<int>{0, 1, 2, 3}));
  ServoPacket p;
  p.num_channels = 16;
  p.frame_rate = 400;
  p.pwm.fill(1500);
  p.pwm[0] = 1900, p.pwm[1] = 1100, p.pwm[2] = 1500, p.pwm[3] = 1900;
  const auto U = m.commands(p);
  ASSERT_TRUE(U);
  EXPECT_EQ(*U, Eigen::Vector4d(1, -1, 0, 1));
}

TEST(ChannelMap, ANamedMapWorksForAnyThrusterCountAndOrder) {
  const std::vector<std::string> six = {"a", "b", "c", "d", "e", "f"};
  const ChannelMap m(six, {{"f", 1}, {"e", 2}, {"d", 3}, {"c", 4}, {"b", 5}, {"a", 20}});
  EXPECT_EQ(m.channelOf(), (std::vector<int>{19, 4, 3, 2, 1, 0}));
  EXPECT_EQ(m.highestChannel(), 20);
  ServoPacket p;
  p.num_channels = 16;
  p.frame_rate = 400;
  p.pwm.fill(1500);
  EXPECT_FALSE(m.commands(p)) << "channel 20 is not in a 16-channel packet";
  p.num_channels = 32;
  p.pwm[19] = 1900;
  const auto U = m.commands(p);
  ASSERT_TRUE(U);
  EXPECT_EQ(U->size(), 6);
  EXPECT_DOUBLE_EQ((*U)[0], 1.0);
}

TEST(ChannelMap, OutOfRangePwmOnAMappedChannelRefusesThePacket) {
  const ChannelMap m(kNames, {});
  ServoPacket p;
  p.num_channels = 16;
  p.frame_rate = 400;
  p.pwm.fill(1500);
  p.pwm[10] = 0;  // an unmapped channel may hold anything
  EXPECT_TRUE(m.commands(p));
  p.pwm[2] = 1099;
  EXPECT_FALSE(m.commands(p));
  p.pwm[2] = 1901;
  EXPECT_FALSE(m.commands(p));
  p.pwm[2] = 0;
  EXPECT_FALSE(m.commands(p));
}

TEST(ChannelMap, BadMapsNameTheKey) {
  auto key = [](const std::vector<std::pair<std::string, int>>& c) {
    try {
      ChannelMap m(kNames, c);
    } catch (const InputError& e) {
      return e.key() + " | " + e.expected();
    }
    return std::string("accepted");
  };
  EXPECT_NE(key({{"port", 1}, {"starboard", 2}, {"gamma", 3}, {"bow", 4}}).find("sitl.channels.bow"), std::string::npos);
  EXPECT_NE(key({{"port", 1}, {"starboard", 2}, {"gamma", 3}}).find("sitl.channels.alpha"), std::string::npos);
  EXPECT_NE(key({{"port", 1}, {"starboard", 1}, {"gamma", 3}, {"alpha", 4}}).find("no other thruster"), std::string::npos);
  EXPECT_NE(key({{"port", 0}, {"starboard", 2}, {"gamma", 3}, {"alpha", 4}}).find("1..32"), std::string::npos);
  EXPECT_NE(key({{"port", 33}, {"starboard", 2}, {"gamma", 3}, {"alpha", 4}}).find("1..32"), std::string::npos);
  EXPECT_EQ(key({{"alpha", 1}, {"gamma", 2}, {"starboard", 3}, {"port", 4}}), "accepted");
}

}  // namespace
}  // namespace seahold::sitl
