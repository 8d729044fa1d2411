#include "seahold/sitl/mavlink.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

namespace seahold::sitl {
namespace {

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

/// CRC-16/MCRF4XX bit by bit (poly 0x1021 reflected = 0x8408, init 0xFFFF, no final XOR): an
/// independent form of the spec's byte-wise crc_accumulate.
std::uint16_t crcBitwise(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408) : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

float f32At(const std::vector<std::uint8_t>& p, std::size_t at) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= std::uint32_t(p[at + static_cast<std::size_t>(i)]) << (8 * i);
  return std::bit_cast<float>(u);
}

/// Checks the framing and the checksum of a packet; returns its payload.
std::vector<std::uint8_t> checkedPayload(const std::vector<std::uint8_t>& p, std::uint32_t msgid, std::uint8_t extra) {
  EXPECT_EQ(p[0], 0xFD);
  const std::size_t len = p[1];
  EXPECT_EQ(p.size(), len + 12);
  EXPECT_EQ(p[2], 0);
  EXPECT_EQ(std::uint32_t(p[7]) | (std::uint32_t(p[8]) << 8) | (std::uint32_t(p[9]) << 16), msgid);
  std::vector<std::uint8_t> covered(p.begin() + 1, p.begin() + 10 + static_cast<long>(len));
  covered.push_back(extra);
  const std::uint16_t crc = crcBitwise(covered);
  EXPECT_EQ(p[10 + len], crc & 0xff);
  EXPECT_EQ(p[11 + len], crc >> 8);
  return {p.begin() + 10, p.begin() + 10 + static_cast<long>(len)};
}

TEST(MavlinkCrc, CatalogueCheckValueOfCrc16Mcrf4xx) {
  // The CRC catalogue's check value of CRC-16/MCRF4XX (MAVLink's "X.25") for "123456789".
  EXPECT_EQ(crcX25(bytesOf("123456789")), 0x6F91);
  EXPECT_EQ(crcBitwise(bytesOf("123456789")), 0x6F91);
}

TEST(MavlinkCrc, CrcExtraDerivedFromTheDefinitionsMatchesThePublishedValues) {
  // Published CRC_EXTRA (mavlink/c_library_v2: MAVLINK_MSG_ID_HEARTBEAT_CRC 50,
  // MAVLINK_MSG_ID_VISION_POSITION_ESTIMATE_CRC 158, MAVLINK_MSG_ID_VISION_POSITION_DELTA_CRC 106),
  // recomputed from the XML fields in wire order with the spec's algorithm.
  const FieldDef heartbeat[] = {{"uint32_t", "custom_mode"}, {"uint8_t", "type"}, {"uint8_t", "autopilot"},
                                {"uint8_t", "base_mode"}, {"uint8_t", "system_status"}, {"uint8_t", "mavlink_version"}};
  EXPECT_EQ(crcExtra("HEARTBEAT", heartbeat), 50);
  EXPECT_EQ(kHeartbeatCrcExtra, 50);
  const FieldDef vpe[] = {{"uint64_t", "usec"}, {"float", "x"},     {"float", "y"},  {"float", "z"},
                          {"float", "roll"},    {"float", "pitch"}, {"float", "yaw"}};
  EXPECT_EQ(crcExtra("VISION_POSITION_ESTIMATE", vpe), 158);
  EXPECT_EQ(kVisionPositionEstimateCrcExtra, crcExtra("VISION_POSITION_ESTIMATE", vpe));
  const FieldDef vpd[] = {{"uint64_t", "time_usec"},       {"uint64_t", "time_delta_usec"},
                          {"float", "angle_delta", 3},     {"float", "position_delta", 3},
                          {"float", "confidence"}};
  EXPECT_EQ(crcExtra("VISION_POSITION_DELTA", vpd), 106);
  EXPECT_EQ(kVisionPositionDeltaCrcExtra, crcExtra("VISION_POSITION_DELTA", vpd));
}

TEST(MavlinkEncoder, VisionPositionEstimateLayoutAndTruncation) {
  MavlinkEncoder enc(1, 197);
  VisionPositionEstimate m{.usec = 123456789012ull, .xyz = Vec3(1.5, -2.25, 3.0), .rpy = Vec3(0.1, -0.2, 0.3)};
  const auto p = enc.encode(m);
  EXPECT_EQ(p[5], 1);
  EXPECT_EQ(p[6], 197);
  const auto payload = checkedPayload(p, 102, 158);
  // 8 + 6 x 4 bytes, then covariance[0] = NaN (unknown); the zero covariance and reset_counter are cut.
  ASSERT_EQ(payload.size(), 36u);
  std::uint64_t usec = 0;
  for (int i = 0; i < 8; ++i) usec |= std::uint64_t(payload[static_cast<std::size_t>(i)]) << (8 * i);
  EXPECT_EQ(usec, 123456789012ull);
  EXPECT_EQ(f32At(payload, 8), 1.5f);
  EXPECT_EQ(f32At(payload, 12), -2.25f);
  EXPECT_EQ(f32At(payload, 16), 3.0f);
  EXPECT_EQ(f32At(payload, 28), 0.3f);
  EXPECT_TRUE(std::isnan(f32At(payload, 32)));
  m.reset_counter = 2;  // the last byte: nothing is cut
  EXPECT_EQ(checkedPayload(enc.encode(m), 102, 158).size(), 117u);
}

TEST(MavlinkEncoder, VisionPositionDeltaLayout) {
  MavlinkEncoder enc;
  const auto p = enc.encode(VisionPositionDelta{.time_usec = 5,
                                                .time_delta_usec = 200000,
                                                .angle_delta = Vec3(0.01, 0.02, 0.03),
                                                .position_delta = Vec3(0.1, 0.2, 0.3),
                                                .confidence = 80});
  const auto payload = checkedPayload(p, 11011, 106);
  ASSERT_EQ(payload.size(), 44u);
  EXPECT_EQ(p[7], 11011 & 0xff);
  EXPECT_EQ(p[8], 11011 >> 8);
  EXPECT_EQ(f32At(payload, 16), 0.01f);
  EXPECT_EQ(f32At(payload, 28), 0.1f);
  EXPECT_EQ(f32At(payload, 40), 80.0f);
}

TEST(MavlinkEncoder, HeartbeatAndSequenceNumbers) {
  MavlinkEncoder enc;
  const auto a = enc.encode(Heartbeat{});
  const auto b = enc.encode(Heartbeat{});
  EXPECT_EQ(checkedPayload(a, 0, 50).size(), 9u);
  EXPECT_EQ(a[4], 0);
  EXPECT_EQ(b[4], 1);
  // An all-zero payload keeps one byte (MAVLink 2 truncation never empties it).
  EXPECT_EQ(checkedPayload(enc.frame(0, 50, std::vector<std::uint8_t>(9, 0)), 0, 50).size(), 1u);
}

}  // namespace
}  // namespace seahold::sitl
