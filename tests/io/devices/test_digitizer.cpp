// The digitizer input over each transport: a file, TCP on loopback, and a pseudo-terminal
// standing in for the serial port.
#include <gtest/gtest.h>

#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "io/devices/digitizer.h"
#include "tests/loopback_server.h"

using namespace flexnav;

namespace {
const std::string kStylus = "# digitizer v1\nF1,1.5,2,3\n\nnot a point\nF2,-4,5,6.25\n7,8,9\n";

void expectStylusPoints(const DigitizedPoints& got) {
  ASSERT_EQ(got.points.labels.size(), 3u);
  EXPECT_EQ(got.points.labels[0], "F1");
  EXPECT_EQ(got.points.labels[2], "P3");
  EXPECT_DOUBLE_EQ(got.points.points_mm[1].z(), 6.25);
  EXPECT_EQ(got.malformed_lines, 1);
}
}  // namespace

TEST(Digitizer, FromAFile) {
  const auto path = std::filesystem::temp_directory_path() / ("flexnav_dig_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << kStylus;
  const auto source = LineSource::open(path.string());
  expectStylusPoints(readDigitizer(*source, 0, 1.0));
  std::filesystem::remove(path);
}

TEST(Digitizer, AFiducialTouchedAgainKeepsItsLastPoint) {
  // Two points of one label were once written, and `register` then refused the file.
  const auto path = std::filesystem::temp_directory_path() / ("flexnav_dig_again_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << "A,1,2,3\nB,4,5,6\nA,1.5,2,3\n";
  const auto source = LineSource::open(path.string());
  const DigitizedPoints got = readDigitizer(*source, 0, 1.0);
  ASSERT_EQ(got.points.labels.size(), 2u);
  EXPECT_EQ(got.touched_again, 1);
  EXPECT_DOUBLE_EQ(got.points.points_mm[0].x(), 1.5);
  std::filesystem::remove(path);
}

TEST(Digitizer, OverTcpOnLoopback) {
  const flexnav::testing::LoopbackServer server;
  std::thread device([&server] {
    const int client = server.acceptClient();
    for (const char c : kStylus) {  // byte by byte: lines arrive in pieces
      ::send(client, &c, 1, 0);
    }
    ::close(client);
  });
  const auto source = LineSource::open(server.address());
  expectStylusPoints(readDigitizer(*source, 0, 2.0));
  device.join();
  EXPECT_THROW(LineSource::open("tcp://127.0.0.1:1"), std::runtime_error);  // nobody listens there
}

TEST(Digitizer, OverASerialPortStandIn) {
  int master = -1, slave = -1;
  char name[256];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  const auto source = LineSource::open(std::string(name) + "?baud=115200");
  ASSERT_EQ(::write(master, kStylus.data(), kStylus.size()), static_cast<ssize_t>(kStylus.size()));
  // A serial line never ends by itself: stop at the count, or after the idle timeout.
  const DigitizedPoints two = readDigitizer(*source, 2, 2.0);
  EXPECT_EQ(two.points.labels.size(), 2u);
  const DigitizedPoints rest = readDigitizer(*source, 0, 0.2);
  EXPECT_EQ(rest.points.labels.size(), 1u);
  ::close(master);
  ::close(slave);
  EXPECT_THROW(LineSource::open("/dev/nonexistent-tty"), std::runtime_error);
  EXPECT_THROW(LineSource::open(std::string(name) + "?baud=12345"), std::runtime_error);
}
