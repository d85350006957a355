// The pose receiver against hostile tracker servers made of plain sockets: a TRANSFORM header
// whose body size is 0xFFFFFFFF or 0xFFFFFFC6, under the tool's name or another's, drops that
// connection with one log line and a count, and the good poses sent on reconnecting arrive; a
// bad CRC drops that pose alone; the receiver stops promptly with a server still connected.
#include <gtest/gtest.h>

#include <memory>

#include "io/igtl/igtl_pose_receiver.h"
#include "io/transport/host_clock.h"
#include "tests/io/igtl/igtl_raw_peer.h"
#include "tests/io/igtl/wait_for.h"

using namespace flexnav;
using flexnav::testing::append;
using flexnav::testing::Bytes;
using flexnav::testing::forgedHeader;
using flexnav::testing::LogLines;
using flexnav::testing::RawScriptServer;
using flexnav::testing::secondsToDestroy;
using flexnav::testing::transformBytes;
using flexnav::testing::waitFor;

namespace {

// Poses at x = 0, 1, .. `count` - 1 mm, stamped now.
Bytes goodPoses(int count) {
  Bytes bytes;
  for (int i = 0; i < count; ++i) append(bytes, transformBytes("BaseToTracker", i, unixNow_us()));
  return bytes;
}

struct Received {
  std::mutex mutex;
  std::vector<double> x_mm;
  std::function<void(const TrackerTransform&)> sink() {
    return [this](const TrackerTransform& transform) {
      std::lock_guard<std::mutex> lock(mutex);
      x_mm.push_back(transform.matrix(0, 3));
    };
  }
};

IgtlAddress baseAt(int port) { return {"127.0.0.1", port, "BaseToTracker"}; }

}  // namespace

TEST(IgtlPoseReceiver, AForgedBodySizeDropsTheConnectionAndThePosesSentOnReconnectingArrive) {
  for (const std::uint64_t size : {0xFFFFFFFFULL, 0xFFFFFFC6ULL}) {
    for (const std::string name : {"BaseToTracker", "StylusToTracker"}) {
      Bytes hostile = forgedHeader("TRANSFORM", name, size);
      append(hostile, goodPoses(3));  // after the forged header: never read as poses
      RawScriptServer server({hostile, goodPoses(20)});
      LogLines log;
      Received received;
      auto receiver = std::make_unique<IgtlPoseReceiver>(baseAt(server.port()), received.sink(), log.sink());
      ASSERT_TRUE(waitFor([&] { return receiver->counts().poses == 20; })) << name << " " << size;
      const IgtlPoseReceiverCounts counts = receiver->counts();
      EXPECT_EQ(counts.connects, 2u);
      EXPECT_EQ(counts.drops.bad_body_size, 1u);
      EXPECT_EQ(counts.drops.bad_header + counts.drops.bad_body + counts.drops.crc_errors, 0u);
      {
        std::lock_guard<std::mutex> lock(received.mutex);
        ASSERT_EQ(received.x_mm.size(), 20u);
        for (int i = 0; i < 20; ++i) EXPECT_EQ(received.x_mm[i], i);
      }
      const std::string peer = "OpenIGTLink server 127.0.0.1:" + std::to_string(server.port());
      const std::vector<std::string> expected = {
          peer + ": connected",
          peer + ": dropped: a TRANSFORM body of " + std::to_string(size) + " bytes (header version 1 allows 48 to 48)",
          peer + ": connected"};
      EXPECT_EQ(log.lines(), expected);
      // The server holds the second connection open, silent: the stop is still prompt (0.1 s promised).
      EXPECT_LT(secondsToDestroy(receiver), 1.0);
    }
  }
}

TEST(IgtlPoseReceiver, ABadCrcDropsThatPoseAloneAndKeepsTheConnection) {
  Bytes stream = goodPoses(1);
  Bytes corrupt = transformBytes("BaseToTracker", 1.0, unixNow_us());
  corrupt.back() ^= 0x40;
  append(stream, corrupt);
  append(stream, transformBytes("BaseToTracker", 2.0, unixNow_us()));
  RawScriptServer server({stream});
  LogLines log;
  Received received;
  auto receiver = std::make_unique<IgtlPoseReceiver>(baseAt(server.port()), received.sink(), log.sink());
  ASSERT_TRUE(waitFor([&] { return receiver->counts().poses == 2 && receiver->counts().drops.crc_errors == 1; }));
  EXPECT_EQ(receiver->counts().connects, 1u);
  EXPECT_TRUE(receiver->counts().connected);
  EXPECT_EQ(log.count("dropped"), 0);
  receiver.reset();
  EXPECT_EQ(received.x_mm, (std::vector<double>{0.0, 2.0}));
}

TEST(IgtlPoseReceiver, StopsPromptlyWhileAServerStallsInTheMiddleOfAHeader) {
  const Bytes pose = goodPoses(1);
  RawScriptServer server({Bytes(pose.begin(), pose.begin() + 30)});
  Received received;
  LogLines log;
  auto receiver = std::make_unique<IgtlPoseReceiver>(baseAt(server.port()), received.sink(), log.sink());
  ASSERT_TRUE(waitFor([&] { return receiver->counts().connected; }));
  EXPECT_LT(secondsToDestroy(receiver), 1.0);
  EXPECT_EQ(log.lines().size(), 1u);  // connected; a stop is not a drop
}
