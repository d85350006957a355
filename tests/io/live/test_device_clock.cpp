// The device's clock on the host's (io/live/device_clock.h): reads that arrive late, as when the
// link or the host is busy for a while, do not move their frames; the clocks' ratio is measured;
// a device opened again starts afresh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "io/live/device_clock.h"

using namespace flexnav;

namespace {

constexpr std::uint64_t kStart_us = 1'700'000'000'000'000;  // the host's wall clock at the first frame
constexpr double kHostPerDevice = 1.0002;                    // the device's crystal 200 ppm slow

std::uint64_t trueHost_us(std::uint64_t stamp_us) {
  return kStart_us + static_cast<std::uint64_t>(std::llround(kHostPerDevice * static_cast<double>(stamp_us)));
}

// A frame every 10 ms in its own read, 0.4 ms after it was stamped, but 250 ms late while the
// host is busy (from 5.0 to 5.5 s) and `late_spell_us` late from 20 s on for 3 s.
std::uint64_t arrival_us(std::uint64_t stamp_us) {
  std::uint64_t delay = 400;
  if (stamp_us >= 5'000'000 && stamp_us < 5'500'000) delay = 250'000;
  if (stamp_us >= 20'000'000 && stamp_us < 23'000'000) delay = 120'000;
  return trueHost_us(stamp_us) + delay;
}

}  // namespace

TEST(DeviceClock, LateReadsDoNotMoveTheirFramesAndTheRatioIsMeasured) {
  DeviceClock clock;
  EXPECT_EQ(clock.hostTime_us(0), 0u);
  double worst_in_spell_us = 0.0, worst_after_us = 0.0;
  for (std::uint64_t stamp = 0; stamp <= 30'000'000; stamp += 10'000) {
    clock.addRead(stamp, arrival_us(stamp));
    const double error = std::abs(static_cast<double>(clock.hostTime_us(stamp)) - static_cast<double>(trueHost_us(stamp)));
    if (stamp >= 5'000'000 && stamp < 5'500'000) worst_in_spell_us = std::max(worst_in_spell_us, error);
    if (stamp >= 23'000'000) worst_after_us = std::max(worst_after_us, error);
    if (stamp >= 1'000'000 && stamp < 5'000'000) {
      EXPECT_LT(error, 500.0) << "stamp " << stamp;
    }
  }
  EXPECT_LT(worst_in_spell_us, 1000.0);  // 250 ms late reads, each frame within 1 ms of when it was
  EXPECT_LT(worst_after_us, 600.0);      // a spell longer than the 2 s looked back: right again after
  EXPECT_NEAR(clock.hostPerDevice(), kHostPerDevice, 2e-5);
}

TEST(DeviceClock, ASpedUpReplayIsPlacedByItsOwnRatioAndAReopenedDeviceStartsAfresh) {
  DeviceClock clock;
  for (std::uint64_t stamp = 0; stamp <= 4'000'000; stamp += 10'000) clock.addRead(stamp, kStart_us + stamp / 4 + 300);
  EXPECT_NEAR(clock.hostPerDevice(), 0.25, 1e-4);
  EXPECT_NEAR(static_cast<double>(clock.hostTime_us(3'000'000)), static_cast<double>(kStart_us + 750'000), 400.0);
  clock.reset();
  EXPECT_EQ(clock.hostTime_us(0), 0u);
  EXPECT_EQ(clock.hostPerDevice(), 1.0);
  clock.addRead(50'000, kStart_us + 9'000'000);  // the device's clock started again
  EXPECT_EQ(clock.hostTime_us(60'000), kStart_us + 9'010'000);
  clock.addRead(10'000, kStart_us + 9'100'000);  // and again, without a reopen
  EXPECT_EQ(clock.hostTime_us(10'000), kStart_us + 9'100'000);
}
