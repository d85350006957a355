// Device addresses: each kind by its prefix, a path otherwise, one clear error for the rest; TCP
// connects that cannot complete give up after kConnectTimeout_s instead of the system's minutes.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <vector>

#include "io/live/device_stream.h"
#include "io/transport/device_registry.h"
#include "tests/error_text.h"
#include "tests/loopback_server.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

// A source that only says which factory made it.
class Named : public ByteSource {
 public:
  explicit Named(std::string name) : name(std::move(name)) {}
  ByteRead read(std::uint8_t*, std::size_t, double) override { return {0, true}; }
  std::string name;
};

std::string openedBy(const DeviceRegistry& registry, const std::string& address) {
  return dynamic_cast<Named&>(*registry.open(address)).name;
}

// Connections nobody accepts, more than the server's accept queue holds: its kernel then drops
// new SYNs, as a host that is down does. Non-blocking, so none of them waits here.
class FullAcceptQueue {
 public:
  explicit FullAcceptQueue(int port) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    for (int i = 0; i < 4; ++i) {
      fds_.push_back(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0));
      ::connect(fds_.back(), reinterpret_cast<sockaddr*>(&address), sizeof address);
    }
  }
  ~FullAcceptQueue() {
    for (int fd : fds_) ::close(fd);
  }

 private:
  std::vector<int> fds_;
};

}  // namespace

TEST(DeviceRegistry, TheLongestPrefixThenAPath) {
  DeviceRegistry r;
  r.add("", "a device path", [](const std::string& rest) { return std::make_unique<Named>("path " + rest); });
  r.add("x:", "x:THING", [](const std::string& rest) { return std::make_unique<Named>("x " + rest); });
  r.add("x:y:", "x:y:THING", [](const std::string& rest) { return std::make_unique<Named>("xy " + rest); });
  EXPECT_EQ(openedBy(r, "/dev/ttyACM0"), "path /dev/ttyACM0");
  EXPECT_EQ(openedBy(r, "x:a"), "x a");
  EXPECT_EQ(openedBy(r, "x:y:b"), "xy b");
  const std::string error = errorOf<std::runtime_error>([&] { r.open("udp://h:1"); });
  EXPECT_EQ(error, "udp://h:1: unknown scheme 'udp' (use a device path, x:THING or x:y:THING)");
}

TEST(DeviceRegistry, AFactorysErrorNamesTheAddress) {
  DeviceRegistry r;
  r.add("bad:", "bad:X", [](const std::string&) -> std::unique_ptr<ByteSource> { throw std::invalid_argument("no X"); });
  EXPECT_EQ(errorOf<std::runtime_error>([&] { r.open("bad:1"); }), "bad:1: no X");
}

TEST(DeviceRegistry, StreamDevicesKnowReplayTheTransportsDoNot) {
  EXPECT_NE(errorOf<std::runtime_error>([] { streamDevices().open("replay:/no/such.fnrec"); }).find("replay:/no/such.fnrec: "),
            std::string::npos);
  // Without the recording module's kind, `replay:x` is a path like any other.
  EXPECT_NE(errorOf<std::runtime_error>([] { DeviceRegistry::transports().open("replay:/no/such.fnrec"); })
                .find("No such file"),
            std::string::npos);
  EXPECT_NE(errorOf<std::runtime_error>([] { streamDevices().open("udp://h:1"); })
                .find("(use a device path, tcp://HOST:PORT or replay:FILE)"),
            std::string::npos);
}

TEST(ByteSource, AConnectThatCannotCompleteGivesUpAfterTheTimeout) {
  const flexnav::testing::LoopbackServer server;  // listens, never accepts
  const FullAcceptQueue full(server.port());
  const auto start = std::chrono::steady_clock::now();
  const std::string error = errorOf<std::runtime_error>([&] { DeviceRegistry::transports().open(server.address()); });
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(error.find("cannot connect: Connection timed out"), std::string::npos) << error;
  EXPECT_GT(waited_s, 0.8 * kConnectTimeout_s);
  EXPECT_LT(waited_s, 1.5 * kConnectTimeout_s);
}

TEST(ByteSource, NobodyListeningIsRefusedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const std::string error = errorOf<std::runtime_error>([] { DeviceRegistry::transports().open("tcp://127.0.0.1:1"); });
  EXPECT_NE(error.find("tcp://127.0.0.1:1: cannot connect: Connection refused"), std::string::npos) << error;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  EXPECT_NE(errorOf<std::runtime_error>([] { DeviceRegistry::transports().open("tcp://127.0.0.1"); }).find("expected tcp://HOST:PORT"),
            std::string::npos);
}

TEST(ByteSource, AFileOrAFolderIsNoDevice) {
  // A recording given without replay: was once decoded as raw bytes; a folder reopened ten times a second.
  const std::string folder = ::testing::TempDir() + "flexnav_not_a_device_" + std::to_string(::getpid());
  ::mkdir(folder.c_str(), 0755);
  const std::string rec = folder + "/r.fnrec", text = folder + "/t.txt";
  ::close(::open(text.c_str(), O_CREAT | O_WRONLY, 0644));
  const int fd = ::open(rec.c_str(), O_CREAT | O_WRONLY, 0644);
  ASSERT_EQ(::write(fd, "FLEXNREC........", 16), 16);
  ::close(fd);
  EXPECT_NE(errorOf([&] { streamDevices().open(rec); }).find("a FlexNav recording, not a device: give replay:PATH"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { streamDevices().open(text); }).find("a regular file, not a device"), std::string::npos);
  EXPECT_NE(errorOf([&] { streamDevices().open(folder); }).find("a directory, not a device"), std::string::npos);
  ::unlink(rec.c_str());
  ::unlink(text.c_str());
  ::rmdir(folder.c_str());
}

TEST(DeviceStream, ADeviceThatEndsAtOnceIsReopenedWithAGrowingBackOff) {
  // /dev/null opens and ends at once, as a device that never sends: it was reopened every 0.1 s.
  DeviceStream stream("/dev/null", /*reconnect=*/true, WireFormat::kAuto);
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1600);
  const auto left = [&] { return std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count(); };
  while (left() > 0.0) stream.read(0.05, left);
  EXPECT_LE(stream.reconnects(), 4);  // after 0.1, 0.3, 0.7 and 1.5 s; a fixed 0.1 s made 15
  EXPECT_GE(stream.reconnects(), 3);
}

