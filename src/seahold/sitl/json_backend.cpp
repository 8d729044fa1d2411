#include "seahold/sitl/json_backend.hpp"

#include <cmath>

#include <fmt/format.h>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::sitl {

namespace {

std::uint16_t u16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

std::uint32_t u32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

void put16(std::uint8_t* b, std::uint16_t v) {
  b[0] = static_cast<std::uint8_t>(v & 0xff);
  b[1] = static_cast<std::uint8_t>(v >> 8);
}

std::string vec(const Vec3& v) { return fmt::format("[{:.9g},{:.9g},{:.9g}]", v.x(), v.y(), v.z()); }

}  // namespace

std::string toString(PacketError e) {
  switch (e) {
    case PacketError::TooShort: return "too short";
    case PacketError::WrongMagic: return "wrong magic";
    case PacketError::Oversized: return "oversized";
    case PacketError::ZeroFrameRate: return "frame_rate 0";
  }
  return "unknown";
}

ParsedPacket parseServoPacket(std::span<const std::uint8_t> d) {
  if (d.size() < 2) return {std::nullopt, PacketError::TooShort};
  const std::uint16_t magic = u16(d, 0);
  std::size_t expected = 0;
  int channels = 0;
  if (magic == kMagic16) expected = kPacketBytes16, channels = 16;
  else if (magic == kMagic32) expected = kPacketBytes32, channels = 32;
  else return {std::nullopt, PacketError::WrongMagic};
  if (d.size() < expected) return {std::nullopt, PacketError::TooShort};
  if (d.size() > expected) return {std::nullopt, PacketError::Oversized};
  ServoPacket p;
  p.frame_rate = u16(d, 2);
  p.frame_count = u32(d, 4);
  p.num_channels = channels;
  for (int i = 0; i < channels; ++i) p.pwm[static_cast<std::size_t>(i)] = u16(d, kHeaderBytes + 2 * static_cast<std::size_t>(i));
  if (p.frame_rate == 0) return {std::nullopt, PacketError::ZeroFrameRate};
  return {p, PacketError::TooShort};
}

std::array<std::uint8_t, kPacketBytes32> encodeServoPacket(const ServoPacket& p, std::size_t* size) {
  SEAHOLD_CHECK(p.num_channels == 16 || p.num_channels == 32, "encodeServoPacket: 16 or 32 channels");
  std::array<std::uint8_t, kPacketBytes32> b{};
  put16(&b[0], p.num_channels == 16 ? kMagic16 : kMagic32);
  put16(&b[2], p.frame_rate);
  for (int i = 0; i < 4; ++i) b[4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((p.frame_count >> (8 * i)) & 0xff);
  for (int i = 0; i < p.num_channels; ++i)
    put16(&b[kHeaderBytes + 2 * static_cast<std::size_t>(i)], p.pwm[static_cast<std::size_t>(i)]);
  *size = p.num_channels == 16 ? kPacketBytes16 : kPacketBytes32;
  return b;
}

StateReply stateReply(double t_s, const Vec6& eta, const Vec6& nu, const Vec6& nu_dot) {
  const Mat3 wRb = rotationFromRpy(eta.tail<3>());
  const Vec3 v_B = nu.head<3>(), omega_B = nu.tail<3>();
  const Vec3 a_B = nu_dot.head<3>() + omega_B.cross(v_B);  // d/dt of v in W, expressed in B
  StateReply r;
  r.timestamp_s = t_s;
  r.gyro_B = omega_B;
  r.accel_body_B = a_B - wRb.transpose() * Vec3(0.0, 0.0, kGravity);
  r.position_W = eta.head<3>();
  r.velocity_W = wRb * v_B;  // (2.1)
  r.attitude = eta.tail<3>();
  return r;
}

std::string replyJson(const StateReply& r) {
  const Eigen::Quaterniond q(rotationFromRpy(r.attitude));
  return fmt::format(
      "\n{{\"timestamp\":{:.9g},\"imu\":{{\"gyro\":{},\"accel_body\":{}}},\"position\":{},\"velocity\":{},"
      "\"attitude\":{},\"quaternion\":[{:.9g},{:.9g},{:.9g},{:.9g}]}}\n",
      r.timestamp_s, vec(r.gyro_B), vec(r.accel_body_B), vec(r.position_W), vec(r.velocity_W), vec(r.attitude),
      q.w(), q.x(), q.y(), q.z());
}

FrameEvent FrameCounter::next(std::uint32_t n) {
  const std::optional<std::uint32_t> last = last_;
  last_ = n;
  if (!last) return FrameEvent::First;
  if (n == *last) return FrameEvent::Duplicate;
  if (n < *last) return FrameEvent::Reset;
  if (n == *last + 1) return FrameEvent::Next;
  lost_ += n - *last - 1;
  return FrameEvent::Lost;
}

}  // namespace seahold::sitl
