#pragma once
// A MAVLink 2 encoder for the few messages seahold sends (https://mavlink.io/en/guide/serialization.html):
//
//   0xFD | len | incompat_flags | compat_flags | seq | sysid | compid | msgid (3 bytes, LE) |
//   payload (len bytes) | checksum (2 bytes, LE)
//
// The payload's fields are in wire order (sorted by type size, largest first, stable; extension
// fields appended after in definition order), little-endian, and trailing zero bytes are cut
// (MAVLink 2 payload truncation; at least one byte stays). The checksum is CRC-16/MCRF4XX (the
// spec's "X.25": polynomial 0x1021 reflected, initial 0xFFFF, no final XOR) over every byte
// after the magic, then over the message's CRC_EXTRA byte: a hash of the message definition,
//   crc = x25("NAME "), then for each non-extension field in wire order x25("type "), x25("name "),
//   and the array length as one byte for arrays; CRC_EXTRA = (crc & 0xFF) ^ (crc >> 8).
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "seahold/core/types.hpp"

namespace seahold::sitl {

/// CRC-16/MCRF4XX: one byte accumulated into crc (start at 0xFFFF).
std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc);
std::uint16_t crcX25(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

/// One field of a message definition, for crcExtra: type as in the XML ("uint64_t", "float"),
/// array_length 0 for a scalar.
struct FieldDef {
  std::string_view type;
  std::string_view name;
  int array_length = 0;
};
/// CRC_EXTRA of a message from its name and non-extension fields in wire order.
std::uint8_t crcExtra(std::string_view message_name, std::span<const FieldDef> wire_fields);

inline constexpr std::uint32_t kVisionPositionEstimateId = 102;
inline constexpr std::uint8_t kVisionPositionEstimateCrcExtra = 158;
inline constexpr std::uint32_t kVisionPositionDeltaId = 11011;
inline constexpr std::uint8_t kVisionPositionDeltaCrcExtra = 106;
inline constexpr std::uint32_t kHeartbeatId = 0;
inline constexpr std::uint8_t kHeartbeatCrcExtra = 50;

/// VISION_POSITION_ESTIMATE (102): local position (NED, m) and attitude (rad) of the vehicle.
struct VisionPositionEstimate {
  std::uint64_t usec = 0;  ///< timestamp, us
  Vec3 xyz = Vec3::Zero();
  Vec3 rpy = Vec3::Zero();
  /// Extension: row-major upper triangle of the 6x6 pose covariance; NaN first = unknown.
  std::array<float, 21> covariance = {std::numeric_limits<float>::quiet_NaN()};
  std::uint8_t reset_counter = 0;  ///< extension: incremented when the estimate jumps (a new station)
};

/// VISION_POSITION_DELTA (11011, ardupilotmega): motion since the previous frame.
struct VisionPositionDelta {
  std::uint64_t time_usec = 0;
  std::uint64_t time_delta_usec = 0;
  Vec3 angle_delta = Vec3::Zero();     ///< rad, body frame of the previous frame (roll, pitch, yaw)
  Vec3 position_delta = Vec3::Zero();  ///< m, in the body frame of the previous frame (forward, right, down)
  double confidence = 0.0;             ///< 0..100 %
};

/// HEARTBEAT (0) of an onboard component (MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID).
struct Heartbeat {};

/// Frames messages with a sequence number that increments per packet.
class MavlinkEncoder {
 public:
  /// system_id: the vehicle's (ArduSub: 1); component_id: MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY = 197.
  explicit MavlinkEncoder(std::uint8_t system_id = 1, std::uint8_t component_id = 197)
      : sysid_(system_id), compid_(component_id) {}
  std::vector<std::uint8_t> encode(const VisionPositionEstimate& m);
  std::vector<std::uint8_t> encode(const VisionPositionDelta& m);
  std::vector<std::uint8_t> encode(const Heartbeat& m);
  /// A whole packet from a message id, its CRC_EXTRA and its full (untruncated) payload.
  std::vector<std::uint8_t> frame(std::uint32_t msgid, std::uint8_t crc_extra, std::vector<std::uint8_t> payload);

 private:
  std::uint8_t sysid_, compid_;
  std::uint8_t seq_ = 0;
};

}  // namespace seahold::sitl
