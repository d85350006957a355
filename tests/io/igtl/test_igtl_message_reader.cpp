// The OpenIGTLink framing FlexNav reads itself: headers the library packed read back field by
// field, the CRC as the library computes it; forged body sizes (0xFFFFFFFF, 0xFFFFFFC6) end the
// stream before a byte is held, under either name; a bad CRC drops that message only; messages
// cut at every byte split alike; a version 2 body's extended header and metadata are stripped;
// large passed-over bodies are never held; the bounds take what FlexNav itself sends.
#include <gtest/gtest.h>

#include <algorithm>

#include <igtlTrackingDataMessage.h>
#include <igtl_util.h>

#include "io/igtl/igtl_message_reader.h"
#include "io/igtl/igtl_pose_receiver.h"
#include "io/igtl/igtl_server.h"
#include "tests/io/igtl/igtl_raw_peer.h"

using namespace flexnav;
using flexnav::testing::append;
using flexnav::testing::Bytes;
using flexnav::testing::forgedHeader;
using flexnav::testing::putBigEndian;
using flexnav::testing::transformBytes;

namespace {

constexpr std::uint64_t kUnix_us = 1765900000123456ULL;

std::vector<IgtlPeerMessage> readAll(IgtlMessageReader& reader, const Bytes& stream, std::size_t piece) {
  std::vector<IgtlPeerMessage> messages;
  for (std::size_t at = 0; at < stream.size(); at += piece)
    reader.feed(stream.data() + at, std::min(piece, stream.size() - at), messages);
  return messages;
}

double xOf(const IgtlPeerMessage& transform) { return trackerTransformOf(transform, 0)->matrix(0, 3); }

// The TRANSFORM of `v1` as header version 2: extended header, content, metadata header, metadata.
Bytes asVersion2(const Bytes& v1, std::uint16_t extended_bytes = 12) {
  const Bytes metadata_header = {0, 1, 0, 3, 0, 0, 0, 0, 0, 2};  // one entry: key of 3, value of 2
  const Bytes metadata = {'K', 'e', 'y', 'O', 'K'};
  Bytes body(12, 0);
  putBigEndian(body, 0, extended_bytes, 2);
  putBigEndian(body, 2, metadata_header.size(), 2);
  putBigEndian(body, 4, metadata.size(), 4);
  body.insert(body.end(), v1.begin() + kIgtlHeaderBytes, v1.end());
  append(body, metadata_header);
  append(body, metadata);
  Bytes message(v1.begin(), v1.begin() + kIgtlHeaderBytes);
  putBigEndian(message, 0, 2, 2);
  putBigEndian(message, 42, body.size(), 8);
  putBigEndian(message, 50, igtlCrc64(body.data(), body.size(), 0), 8);
  append(message, body);
  return message;
}

}  // namespace

TEST(IgtlHeader, ReadsWhatTheLibraryPackedWithItsCrc) {
  const Bytes bytes = transformBytes("BaseToTracker", 12.5, kUnix_us);
  ASSERT_EQ(bytes.size(), kIgtlHeaderBytes + 48);
  IgtlHeader header;
  ASSERT_EQ(parseIgtlHeader(bytes.data(), header), "");
  EXPECT_EQ(header.version, 1);
  EXPECT_EQ(header.type, "TRANSFORM");
  EXPECT_EQ(header.name, "BaseToTracker");
  EXPECT_EQ(header.body_bytes, 48u);
  EXPECT_NEAR(igtlTimestamp_s(header.timestamp), kUnix_us * 1e-6, 1e-6);
  Bytes body(bytes.begin() + kIgtlHeaderBytes, bytes.end());
  EXPECT_EQ(header.crc, igtlCrc64(body.data(), body.size(), 0));
  EXPECT_EQ(header.crc, crc64(body.data(), body.size(), 0));  // the library's
  EXPECT_EQ(igtlCrc64(body.data() + 20, 28, igtlCrc64(body.data(), 20, 0)), header.crc);  // continued in pieces
}

TEST(IgtlHeader, RefusesOtherVersionsUnprintableTypesAndControlCharactersInNames) {
  IgtlHeader header;
  Bytes bytes = forgedHeader("TRANSFORM", "Base", 48);
  putBigEndian(bytes, 0, 3, 2);
  EXPECT_EQ(parseIgtlHeader(bytes.data(), header), "header version 3 (OpenIGTLink has 1 and 2)");
  putBigEndian(bytes, 0, 0, 2);
  EXPECT_EQ(parseIgtlHeader(bytes.data(), header), "header version 0 (OpenIGTLink has 1 and 2)");
  EXPECT_EQ(parseIgtlHeader(forgedHeader("", "Base", 0).data(), header), "a message type that is not ASCII text");
  EXPECT_EQ(parseIgtlHeader(forgedHeader("TRANS\x01", "Base", 0).data(), header), "a message type that is not ASCII text");
  EXPECT_EQ(parseIgtlHeader(forgedHeader("TRANSFORM", "Ba\nse", 0).data(), header), "a device name with control characters");
  EXPECT_EQ(parseIgtlHeader(forgedHeader("GET_STATUS", "", 0).data(), header), "");
}

TEST(IgtlMessageReader, ForgedBodySizesEndTheStreamBeforeAnyByteIsHeld) {
  for (const std::uint64_t size : {0xFFFFFFFFULL, 0xFFFFFFC6ULL, 0xFFFFFFFFFFFFFFFFULL, 47ULL, 0ULL}) {
    for (const std::string name : {"BaseToTracker", "StylusToTracker"}) {
      IgtlMessageReader reader(poseReadRules("BaseToTracker"));
      Bytes stream = forgedHeader("TRANSFORM", name, size);
      append(stream, transformBytes("BaseToTracker", 1.0, kUnix_us));
      EXPECT_TRUE(readAll(reader, stream, stream.size()).empty());
      EXPECT_EQ(reader.error(), "a TRANSFORM body of " + std::to_string(size) + " bytes (header version 1 allows 48 to 48)");
      EXPECT_EQ(reader.drops().bad_body_size, 1u);
      EXPECT_EQ(reader.heldBytes(), 0u);
      EXPECT_TRUE(readAll(reader, transformBytes("BaseToTracker", 1.0, kUnix_us), 106).empty());  // nothing after
    }
  }
  IgtlMessageReader requests(igtlRequestRules());
  readAll(requests, forgedHeader("GET_STATUS", "", 0xFFFFFFC6ULL), kIgtlHeaderBytes);
  EXPECT_EQ(requests.error(), "a GET_STATUS body of 4294967238 bytes (header version 1 allows 0 to 0)");
  IgtlMessageReader other(igtlRequestRules());
  readAll(other, forgedHeader("STRING", "Note", 65537), kIgtlHeaderBytes);
  EXPECT_EQ(other.error(), "a STRING body of 65537 bytes (header version 1 allows 0 to 65536)");
}

TEST(IgtlMessageReader, SplitsAStreamCutAnywhereAndPassesOverWhatItDoesNotKeep) {
  Bytes stream = transformBytes("BaseToTracker", 1.0, kUnix_us);
  append(stream, transformBytes("StylusToTracker", 5.0, kUnix_us));
  appendStatus(stream, "Tracker", IgtlStatusCode::kOk, "fine", kUnix_us);
  append(stream, transformBytes("BaseToTracker", 2.0, kUnix_us + 5000));
  for (std::size_t piece = 1; piece <= stream.size(); ++piece) {
    IgtlMessageReader reader(poseReadRules("BaseToTracker"));
    const std::vector<IgtlPeerMessage> messages = readAll(reader, stream, piece);
    ASSERT_EQ(messages.size(), 2u) << "pieces of " << piece;
    EXPECT_EQ(xOf(messages[0]), 1.0);
    EXPECT_EQ(xOf(messages[1]), 2.0);
    EXPECT_EQ(trackerTransformOf(messages[1], 0)->stamp_unix_us, kUnix_us + 5000);
    EXPECT_EQ(reader.passedOver(), 2u);
    EXPECT_FALSE(reader.failed());
    EXPECT_EQ(reader.heldBytes(), 0u);
  }
}

TEST(IgtlMessageReader, ABadCrcDropsThatMessageAloneAndIsCounted) {
  Bytes stream = transformBytes("BaseToTracker", 1.0, kUnix_us);
  stream.back() ^= 0x01;  // the translation's last byte
  append(stream, transformBytes("BaseToTracker", 2.0, kUnix_us));
  IgtlMessageReader reader(poseReadRules("BaseToTracker"));
  const std::vector<IgtlPeerMessage> messages = readAll(reader, stream, 7);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(xOf(messages[0]), 2.0);
  EXPECT_EQ(reader.drops().crc_errors, 1u);
  EXPECT_FALSE(reader.failed());
}

TEST(IgtlMessageReader, TakesAVersion2BodyLessItsExtendedHeaderAndMetadata) {
  const Bytes v2 = asVersion2(transformBytes("BaseToTracker", 3.0, kUnix_us));
  IgtlMessageReader reader(poseReadRules("BaseToTracker"));
  const std::vector<IgtlPeerMessage> messages = readAll(reader, v2, 5);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].header.version, 2);
  EXPECT_EQ(messages[0].content.size(), 48u);
  EXPECT_EQ(xOf(messages[0]), 3.0);

  IgtlMessageReader bad(poseReadRules("BaseToTracker"));
  readAll(bad, asVersion2(transformBytes("BaseToTracker", 3.0, kUnix_us), 4), 64);
  EXPECT_EQ(bad.error(), "a TRANSFORM body of 75 bytes with an extended header of 4 and metadata of 15");
  EXPECT_EQ(bad.drops().bad_body, 1u);
}

TEST(IgtlMessageReader, NeverHoldsThePassedOverBodyOfALargeMessage) {
  Bytes image = forgedHeader("IMAGE", "Video", 1 << 20);
  image.resize(kIgtlHeaderBytes + (1 << 20), 0x5a);
  putBigEndian(image, 50, igtlCrc64(image.data() + kIgtlHeaderBytes, 1 << 20, 0), 8);
  append(image, transformBytes("BaseToTracker", 4.0, kUnix_us));
  IgtlMessageReader reader(poseReadRules("BaseToTracker"));
  std::vector<IgtlPeerMessage> messages;
  std::size_t held_max = 0;
  for (std::size_t at = 0; at < image.size(); at += 4096) {
    reader.feed(image.data() + at, std::min<std::size_t>(4096, image.size() - at), messages);
    held_max = std::max(held_max, reader.heldBytes());
  }
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(xOf(messages[0]), 4.0);
  EXPECT_EQ(reader.passedOver(), 1u);
  EXPECT_LE(held_max, kIgtlHeaderBytes);
}

// What FlexNav's server sends at its largest, and what a library client asks, fit the bounds.
TEST(IgtlMessageReader, TheBoundsTakeTheLargestCentrelineAndTrackingDataFlexNavSends) {
  std::vector<CentrelineSample> centreline(kIgtlMaxCentrelinePoints);
  for (std::size_t i = 0; i < centreline.size(); ++i) centreline[i].arc_mm = static_cast<double>(i);
  IgtlBytes polydata;
  appendCentreline(polydata, "Centreline", centreline, kUnix_us);
  EXPECT_LE(polydata.size() - kIgtlHeaderBytes, igtlBodyBounds("POLYDATA", 0).max_bytes);
  std::vector<std::pair<std::string, Eigen::Matrix4d>> elements(kIgtlMaxTrackingElements,
                                                                {"Sensor999ToTracker", Eigen::Matrix4d::Identity()});
  IgtlBytes tdata;
  appendTrackingData(tdata, "FlexNav", elements, kUnix_us);
  EXPECT_EQ(tdata.size() - kIgtlHeaderBytes, igtlBodyBounds("TDATA", 0).max_bytes);

  igtl::StartTrackingDataMessage::Pointer start = igtl::StartTrackingDataMessage::New();
  start->SetDeviceName("Slicer");
  start->SetCoordinateName("RAS");
  start->Pack();
  const auto* packed = static_cast<const std::uint8_t*>(start->GetPackPointer());
  IgtlMessageReader reader(igtlRequestRules());
  const std::vector<IgtlPeerMessage> requests = readAll(reader, Bytes(packed, packed + start->GetPackSize()), 1);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].header.type, "STT_TDATA");
  EXPECT_EQ(requests[0].content.size(), 36u);
}
