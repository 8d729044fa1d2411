#include "seahold/sitl/json_backend.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "seahold/core/rotation.hpp"

namespace seahold::sitl {
namespace {

ServoPacket packet(int channels, std::uint32_t frame, std::uint16_t pwm = 1500) {
  ServoPacket p;
  p.frame_rate = 400;
  p.frame_count = frame;
  p.num_channels = channels;
  for (int i = 0; i < channels; ++i) p.pwm[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(pwm + i);
  return p;
}

TEST(ServoPacket, SixteenAndThirtyTwoChannelsRoundTrip) {
  for (int channels : {16, 32}) {
    std::size_t n = 0;
    const auto bytes = encodeServoPacket(packet(channels, 0x01020304u), &n);
    EXPECT_EQ(n, channels == 16 ? 40u : 72u);
    EXPECT_EQ(bytes[0] | (bytes[1] << 8), channels == 16 ? 18458 : 29569);  // the readme's magics
    const ParsedPacket r = parseServoPacket(std::span(bytes.data(), n));
    ASSERT_TRUE(r.packet);
    EXPECT_EQ(r.packet->num_channels, channels);
    EXPECT_EQ(r.packet->frame_rate, 400);
    EXPECT_EQ(r.packet->frame_count, 0x01020304u);
    for (int i = 0; i < channels; ++i) EXPECT_EQ(r.packet->pwm[static_cast<std::size_t>(i)], 1500 + i);
  }
}

TEST(ServoPacket, LittleEndianLayoutOfTheReadme) {
  // uint16 magic, uint16 frame_rate, uint32 frame_count, uint16 pwm[16], written by hand.
  std::vector<std::uint8_t> b = {0x1A, 0x48, 0x90, 0x01, 0x07, 0x00, 0x00, 0x00};
  for (int i = 0; i < 16; ++i) b.push_back(0xDC), b.push_back(0x05);  // 1500
  const ParsedPacket r = parseServoPacket(b);
  ASSERT_TRUE(r.packet);
  EXPECT_EQ(r.packet->frame_rate, 400);
  EXPECT_EQ(r.packet->frame_count, 7u);
  EXPECT_EQ(r.packet->pwm[15], 1500);
}

TEST(ServoPacket, MalformedAreRefusedWithTheirReason) {
  std::size_t n = 0;
  auto bytes = encodeServoPacket(packet(16, 1), &n);
  EXPECT_EQ(parseServoPacket(std::span(bytes.data(), 0)).error, PacketError::TooShort);
  EXPECT_EQ(parseServoPacket(std::span(bytes.data(), 1)).error, PacketError::TooShort);
  EXPECT_EQ(parseServoPacket(std::span(bytes.data(), n - 1)).error, PacketError::TooShort);
  EXPECT_EQ(parseServoPacket(std::span(bytes.data(), n + 1)).error, PacketError::Oversized);
  EXPECT_FALSE(parseServoPacket(std::span(bytes.data(), n + 1)).packet);
  auto wrong = bytes;
  wrong[0] ^= 1;
  EXPECT_EQ(parseServoPacket(std::span(wrong.data(), n)).error, PacketError::WrongMagic);
  auto zero = packet(16, 1);
  zero.frame_rate = 0;
  const auto z = encodeServoPacket(zero, &n);
  EXPECT_EQ(parseServoPacket(std::span(z.data(), n)).error, PacketError::ZeroFrameRate);
  // A 32-channel magic on a 16-channel body is short.
  auto mixed = bytes;
  mixed[0] = 29569 & 0xff, mixed[1] = 29569 >> 8;
  EXPECT_EQ(parseServoPacket(std::span(mixed.data(), 40)).error, PacketError::TooShort);
}

TEST(StateReply, StillLevelVehicleReadsMinusGravity) {
  const StateReply r = stateReply(1.5, Vec6::Zero(), Vec6::Zero(), Vec6::Zero());
  EXPECT_DOUBLE_EQ(r.timestamp_s, 1.5);
  EXPECT_NEAR((r.accel_body_B - Vec3(0, 0, -kGravity)).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.velocity_W, Vec3::Zero());
}

TEST(StateReply, GravityRotatesIntoATiltedBody) {
  Vec6 eta = Vec6::Zero();
  eta[4] = 0.3;  // pitch up: gravity has a forward body component, f_x = +g sin(theta)
  const StateReply r = stateReply(0, eta, Vec6::Zero(), Vec6::Zero());
  EXPECT_NEAR(r.accel_body_B.x(), kGravity * std::sin(0.3), 1e-12);
  EXPECT_NEAR(r.accel_body_B.z(), -kGravity * std::cos(0.3), 1e-12);
  EXPECT_NEAR(r.accel_body_B.norm(), kGravity, 1e-12);
}

TEST(StateReply, VelocityIsRotatedToNedAndTurningAddsCentripetalAcceleration) {
  Vec6 eta = Vec6::Zero();
  eta[5] = M_PI / 2;  // heading east
  Vec6 nu = Vec6::Zero();
  nu[0] = 2.0;   // u
  nu[5] = 0.5;   // r
  const StateReply r = stateReply(0, eta, nu, Vec6::Zero());
  EXPECT_NEAR((r.velocity_W - Vec3(0, 2.0, 0)).norm(), 0.0, 1e-12);
  // omega x v = (0, 0, r) x (u, 0, 0) = (0, r u, 0): the acceleration towards the turn's centre.
  EXPECT_NEAR(r.accel_body_B.y(), 0.5 * 2.0, 1e-12);
  EXPECT_EQ(r.gyro_B, Vec3(0, 0, 0.5));
}

TEST(StateReply, JsonHasEveryFieldTheReadmeRequiresAndIsNewlineFramed) {
  Vec6 eta;
  eta << 1, 2, 3, 0.1, -0.2, 0.3;
  const std::string text = replyJson(stateReply(2.5, eta, Vec6::Zero(), Vec6::Zero()));
  ASSERT_GE(text.size(), 2u);
  EXPECT_EQ(text.front(), '\n');
  EXPECT_EQ(text.back(), '\n');
  const auto j = nlohmann::json::parse(text.substr(1, text.size() - 2));
  EXPECT_DOUBLE_EQ(j["timestamp"].get<double>(), 2.5);
  EXPECT_EQ(j["imu"]["gyro"].size(), 3u);
  EXPECT_EQ(j["imu"]["accel_body"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["position"][2].get<double>(), 3.0);
  EXPECT_EQ(j["velocity"].size(), 3u);
  EXPECT_NEAR(j["attitude"][1].get<double>(), -0.2, 1e-9);
  // The quaternion (w, x, y, z) is the attitude's rotation.
  const Eigen::Quaterniond q(j["quaternion"][0].get<double>(), j["quaternion"][1].get<double>(),
                             j["quaternion"][2].get<double>(), j["quaternion"][3].get<double>());
  EXPECT_NEAR((q.toRotationMatrix() - rotationFromRpy(eta.tail<3>())).norm(), 0.0, 1e-8);
}

TEST(FrameCounter, ClassifiesNextDuplicateLostAndReset) {
  FrameCounter c;
  EXPECT_EQ(c.next(10), FrameEvent::First);
  EXPECT_EQ(c.next(11), FrameEvent::Next);
  EXPECT_EQ(c.next(11), FrameEvent::Duplicate);
  EXPECT_EQ(c.next(15), FrameEvent::Lost);
  EXPECT_EQ(c.lost(), 3u);
  EXPECT_EQ(c.next(0), FrameEvent::Reset);
  EXPECT_EQ(c.next(1), FrameEvent::Next);
  EXPECT_EQ(c.lost(), 3u);
}

}  // namespace
}  // namespace seahold::sitl
