#pragma once
// ArduPilot's SITL JSON physics backend, the wire format (ArduPilot,
// libraries/SITL/examples/JSON/readme.md):
//
//   SITL -> physics (UDP, binary, little-endian, port 9002 by default):
//     uint16 magic = 18458 | uint16 frame_rate | uint32 frame_count | uint16 pwm[16]   (40 bytes)
//     uint16 magic = 29569 | uint16 frame_rate | uint32 frame_count | uint16 pwm[32]   (72 bytes,
//                                                                    SERVO_32_ENABLE = 1)
//   frame_rate is the step the physics should take (SIM_RATE_HZ), frame_count increments per
//   frame, is reset when SITL restarts, and a frame is re-sent unchanged after 10 s without a
//   reply. pwm is in microseconds.
//   physics -> SITL: one JSON object, newline-terminated, to the sender's address:
//     timestamp (s, absolute physics time), imu {gyro [p q r] rad/s body, accel_body [x y z]
//     m/s^2 body}, position [N E D] m, velocity [N E D] m/s, attitude [roll pitch yaw] rad
//     (or quaternion [q1 q2 q3 q4]; this adapter sends both).
//
// The accelerometer reads specific force, f_B = a_B - R_WB^T g_W with g_W = (0, 0, g) in NED:
// a still vehicle reads (0, 0, -g).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "seahold/core/types.hpp"

namespace seahold::sitl {

inline constexpr std::uint16_t kMagic16 = 18458;
inline constexpr std::uint16_t kMagic32 = 29569;
inline constexpr std::size_t kHeaderBytes = 8;
inline constexpr std::size_t kPacketBytes16 = kHeaderBytes + 2 * 16;
inline constexpr std::size_t kPacketBytes32 = kHeaderBytes + 2 * 32;
inline constexpr double kGravity = 9.80665;  ///< m/s^2, standard gravity (ArduPilot's GRAVITY_MSS)

struct ServoPacket {
  std::uint16_t frame_rate = 0;  ///< Hz: the physics step is 1 / frame_rate
  std::uint32_t frame_count = 0;
  int num_channels = 0;          ///< 16 or 32
  std::array<std::uint16_t, 32> pwm{};  ///< us; entries past num_channels are 0
};

/// Why a datagram was not a servo packet.
enum class PacketError {
  TooShort,      ///< fewer bytes than the magic's packet (or than a magic)
  WrongMagic,    ///< neither 18458 nor 29569
  Oversized,     ///< more bytes than the magic's packet
  ZeroFrameRate, ///< frame_rate = 0: no time step
};
std::string toString(PacketError e);

struct ParsedPacket {
  std::optional<ServoPacket> packet;
  PacketError error = PacketError::TooShort;  ///< meaningful when packet is empty
};

/// Parses one datagram strictly: the size must be exactly that of its magic's packet.
ParsedPacket parseServoPacket(std::span<const std::uint8_t> datagram);

/// Serialises a packet (the fake SITL of the tests; the inverse of parseServoPacket).
std::array<std::uint8_t, kPacketBytes32> encodeServoPacket(const ServoPacket& p, std::size_t* size);

/// The state sent back, in ArduPilot's frames.
struct StateReply {
  double timestamp_s = 0.0;
  Vec3 gyro_B = Vec3::Zero();        ///< p q r, rad/s
  Vec3 accel_body_B = Vec3::Zero();  ///< specific force, m/s^2
  Vec3 position_W = Vec3::Zero();    ///< N E D, m
  Vec3 velocity_W = Vec3::Zero();    ///< N E D, m/s
  Vec3 attitude = Vec3::Zero();      ///< roll pitch yaw, rad
};

/// The reply from the vehicle's state: eta, nu (Fossen, NED/body), nu_dot (body acceleration).
/// The body linear acceleration in the (rotating) body frame is nu_dot_1 + omega x v.
StateReply stateReply(double t_s, const Vec6& eta, const Vec6& nu, const Vec6& nu_dot);

/// "\n{...}\n": the JSON text ArduPilot reads (the readme asks for a newline before and after).
std::string replyJson(const StateReply& r);

/// What a frame_count says about the stream.
enum class FrameEvent {
  First,      ///< the first frame seen
  Next,       ///< frame_count = previous + 1
  Duplicate,  ///< the same frame_count again (SITL re-sends after 10 s without a reply)
  Lost,       ///< frames skipped: frame_count > previous + 1
  Reset,      ///< frame_count went back: SITL restarted, the vehicle starts again
};

/// Classifies frame counts in arrival order.
class FrameCounter {
 public:
  FrameEvent next(std::uint32_t frame_count);
  std::uint64_t lost() const { return lost_; }  ///< frames skipped in total
 private:
  std::optional<std::uint32_t> last_;
  std::uint64_t lost_ = 0;
};

}  // namespace seahold::sitl
