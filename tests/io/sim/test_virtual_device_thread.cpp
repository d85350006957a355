// The virtual device's link waited for with a bound (io/sim/virtual_device.h) and the device on a
// thread of its own (io/sim/virtual_device_thread.h): started, joined, stopped early, its error
// passed on.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/sim/virtual_device.h"
#include "io/sim/virtual_device_thread.h"
#include "tests/error_text.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

VirtualDeviceSettings shortDevice(const std::string& link, double seconds) {
  VirtualDeviceSettings s;
  s.sensors = 4;
  s.rate_hz = 100.0;
  s.seconds = seconds;
  s.link_path = link;
  s.wait_reader_s = 0.05;  // no reader here: streams to nobody
  return s;
}

}  // namespace

TEST(WaitForDevice, TrueOnceTheLinkIsThereFalseAfterTheTimeout) {
  const std::string path = uniqueDeviceLink("test_wait");
  std::filesystem::remove(path);
  const auto start = Clock::now();
  EXPECT_FALSE(waitForDevice(path, 0.2));
  EXPECT_GE(secondsSince(start), 0.2);
  EXPECT_LT(secondsSince(start), 1.0);
  std::ofstream(path) << "";
  EXPECT_TRUE(waitForDevice(path, 0.0));
  std::filesystem::remove(path);
  EXPECT_NE(uniqueDeviceLink("a"), uniqueDeviceLink("b"));
  EXPECT_EQ(std::filesystem::path(uniqueDeviceLink("a")).extension(), ".tty");
}

TEST(VirtualDeviceThread, StreamsEveryFrameAndRemovesItsLink) {
  const std::string link = uniqueDeviceLink("test_thread");
  VirtualDeviceThread device(shortDevice(link, 0.2), 5.0);
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  const VirtualDeviceCounts sent = device.finish();
  EXPECT_EQ(sent.frames_sent + sent.frames_unsent + sent.frames_dropped, 20u);
  EXPECT_FALSE(std::filesystem::exists(link));
}

TEST(VirtualDeviceThread, GivenUpItStopsEarly) {
  const auto start = Clock::now();
  {
    VirtualDeviceThread device(shortDevice(uniqueDeviceLink("test_stop"), 60.0), 5.0);
  }
  EXPECT_LT(secondsSince(start), 3.0);  // not the 60 s stream
}

TEST(VirtualDeviceThread, ALinkThatCannotBeMadeIsTheDevicesOwnError) {
  const std::string error = errorOf([] { VirtualDeviceThread device(shortDevice("/no-such-folder/tty", 1.0), 0.3); });
  EXPECT_NE(error.find("cannot create --link /no-such-folder/tty"), std::string::npos) << error;
}
