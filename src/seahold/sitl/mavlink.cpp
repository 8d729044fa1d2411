#include "seahold/sitl/mavlink.hpp"

#include <bit>
#include <cstring>

namespace seahold::sitl {

namespace {

struct Payload {
  std::vector<std::uint8_t> bytes;
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xff));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xff));
  }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
};

}  // namespace

std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc) {
  // The spec's crc_accumulate (the MCRF4XX update without a bit loop).
  std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ (crc & 0xff));
  tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crcX25(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (std::uint8_t b : bytes) crc = crcAccumulate(b, crc);
  return crc;
}

std::uint8_t crcExtra(std::string_view name, std::span<const FieldDef> fields) {
  std::uint16_t crc = 0xFFFF;
  auto text = [&crc](std::string_view s) {
    for (char c : s) crc = crcAccumulate(static_cast<std::uint8_t>(c), crc);
    crc = crcAccumulate(' ', crc);
  };
  text(name);
  for (const FieldDef& f : fields) {
    text(f.type);
    text(f.name);
    if (f.array_length > 0) crc = crcAccumulate(static_cast<std::uint8_t>(f.array_length), crc);
  }
  return static_cast<std::uint8_t>((crc & 0xff) ^ (crc >> 8));
}

std::vector<std::uint8_t> MavlinkEncoder::frame(std::uint32_t msgid, std::uint8_t crc_extra,
                                                std::vector<std::uint8_t> payload) {
  while (payload.size() > 1 && payload.back() == 0) payload.pop_back();  // MAVLink 2 truncation
  std::vector<std::uint8_t> p;
  p.reserve(payload.size() + 12);
  p.push_back(0xFD);
  p.push_back(static_cast<std::uint8_t>(payload.size()));
  p.push_back(0);  // incompat_flags: unsigned
  p.push_back(0);  // compat_flags
  p.push_back(seq_++);
  p.push_back(sysid_);
  p.push_back(compid_);
  for (int i = 0; i < 3; ++i) p.push_back(static_cast<std::uint8_t>((msgid >> (8 * i)) & 0xff));
  p.insert(p.end(), payload.begin(), payload.end());
  std::uint16_t crc = crcX25(std::span<const std::uint8_t>(p).subspan(1));
  crc = crcAccumulate(crc_extra, crc);
  p.push_back(static_cast<std::uint8_t>(crc & 0xff));
  p.push_back(static_cast<std::uint8_t>(crc >> 8));
  return p;
}

std::vector<std::uint8_t> MavlinkEncoder::encode(const VisionPositionEstimate& m) {
  Payload b;
  b.u64(m.usec);
  for (int i = 0; i < 3; ++i) b.f32(m.xyz[i]);
  for (int i = 0; i < 3; ++i) b.f32(m.rpy[i]);
  for (float c : m.covariance) b.f32(c);
  b.u8(m.reset_counter);
  return frame(kVisionPositionEstimateId, kVisionPositionEstimateCrcExtra, std::move(b.bytes));
}

std::vector<std::uint8_t> MavlinkEncoder::encode(const VisionPositionDelta& m) {
  Payload b;
  b.u64(m.time_usec);
  b.u64(m.time_delta_usec);
  for (int i = 0; i < 3; ++i) b.f32(m.angle_delta[i]);
  for (int i = 0; i < 3; ++i) b.f32(m.position_delta[i]);
  b.f32(m.confidence);
  return frame(kVisionPositionDeltaId, kVisionPositionDeltaCrcExtra, std::move(b.bytes));
}

std::vector<std::uint8_t> MavlinkEncoder::encode(const Heartbeat&) {
  Payload b;
  b.u32(0);   // custom_mode
  b.u8(18);   // type: MAV_TYPE_ONBOARD_CONTROLLER
  b.u8(8);    // autopilot: MAV_AUTOPILOT_INVALID
  b.u8(0);    // base_mode
  b.u8(4);    // system_status: MAV_STATE_ACTIVE
  b.u8(3);    // mavlink_version
  return frame(kHeartbeatId, kHeartbeatCrcExtra, std::move(b.bytes));
}

}  // namespace seahold::sitl
