// The firmware encoder on the host, linked alone (flexnav_firmware): its bytes as the wire
// protocol lays them out (docs/protocol.md), independently of FlexNav's decoder.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexnav_frame.h"
#include "flexnav_text_line.h"

namespace {

std::vector<int16_t> countsOf(int sensors) {
  std::vector<int16_t> counts(static_cast<size_t>(sensors) * FLEXNAV_AXES);
  for (size_t i = 0; i < counts.size(); ++i) counts[i] = static_cast<int16_t>(static_cast<int>(i * 1237) % 65536 - 32768);
  return counts;
}

uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

TEST(FirmwareFrame, Crc16IsCcittFalseOnTheStandardCheckString) {
  const char* check = "123456789";
  EXPECT_EQ(flexnav_crc16(reinterpret_cast<const uint8_t*>(check), 9), 0x29B1);
  EXPECT_EQ(flexnav_crc16(nullptr, 0), 0xFFFF);
}

TEST(FirmwareFrame, LaysOutHeaderSamplesAndCrcLittleEndian) {
  const std::vector<int16_t> counts = countsOf(3);
  std::array<uint8_t, FLEXNAV_MAX_FRAME_BYTES> out{};
  const size_t n = flexnav_encode_frame(out.data(), out.size(), 0xBEEF, 0x01020304u, 3, counts.data());
  ASSERT_EQ(n, FLEXNAV_FRAME_BYTES(3));
  EXPECT_EQ(n, 12u + 3u * 9u * 2u + 2u);
  EXPECT_EQ(out[0], 0xA5);
  EXPECT_EQ(out[1], 0x5A);
  EXPECT_EQ(out[2], FLEXNAV_PROTOCOL_VERSION);
  EXPECT_EQ(out[3], FLEXNAV_FRAME_IMU);
  EXPECT_EQ(le16(&out[4]), 0xBEEF);
  EXPECT_EQ(out[6], 0x04);
  EXPECT_EQ(out[9], 0x01);
  EXPECT_EQ(out[10], 3);
  for (size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(static_cast<int16_t>(le16(&out[12 + 2 * i])), counts[i]) << i;
  EXPECT_EQ(le16(&out[n - 2]), flexnav_crc16(out.data() + 2, n - 4));  // version .. the last sample byte
}

TEST(FirmwareFrame, RefusesTooSmallBuffersAndBadSensorCounts) {
  const std::vector<int16_t> counts = countsOf(FLEXNAV_MAX_SENSORS + 1);
  std::vector<uint8_t> out(FLEXNAV_FRAME_BYTES(FLEXNAV_MAX_SENSORS + 1));
  EXPECT_EQ(flexnav_encode_frame(out.data(), FLEXNAV_FRAME_BYTES(2) - 1, 0, 0, 2, counts.data()), 0u);
  EXPECT_EQ(flexnav_encode_frame(out.data(), out.size(), 0, 0, 0, counts.data()), 0u);
  EXPECT_EQ(flexnav_encode_frame(out.data(), out.size(), 0, 0, FLEXNAV_MAX_SENSORS + 1, counts.data()), 0u);
  EXPECT_EQ(flexnav_encode_frame(out.data(), out.size(), 0, 0, FLEXNAV_MAX_SENSORS, counts.data()), FLEXNAV_MAX_FRAME_BYTES);
}

TEST(FirmwareTextLine, WritesTheFieldsAndTheirXorChecksum) {
  const int16_t counts[9] = {1, -2, 3, -32768, 32767, 0, 10, -10, 7};
  char line[FLEXNAV_TEXT_LINE_BYTES(1) + 1];
  const size_t n = flexnav_encode_text_line(line, sizeof line, 65535, 4294967295u, 1, counts);
  const std::string body = "FN1,65535,4294967295,1,1,-2,3,-32768,32767,0,10,-10,7";
  ASSERT_EQ(n, body.size() + 6);
  EXPECT_EQ(std::string(line, 1 + body.size()), "$" + body);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", flexnav_text_checksum(body.data(), body.size()));
  EXPECT_EQ(std::string(line + 1 + body.size()), std::string("*") + hex + "\r\n");
  EXPECT_LE(n + 1, sizeof line);  // the worst case fits the documented size
}

TEST(FirmwareTextLine, RefusesWhatDoesNotFitAndLeavesNoLine) {
  const std::vector<int16_t> counts = countsOf(2);
  char line[16];
  std::memset(line, 'x', sizeof line);
  EXPECT_EQ(flexnav_encode_text_line(line, sizeof line, 1, 2, 2, counts.data()), 0u);
  EXPECT_EQ(line[0], '\0');
  EXPECT_EQ(flexnav_encode_text_line(line, sizeof line, 1, 2, 0, counts.data()), 0u);
}

}  // namespace
