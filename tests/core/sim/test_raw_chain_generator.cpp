// The virtual device's sample generator: the counts have the simulator's int16 scaling and are
// seeded.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/raw_chain_generator.h"

using namespace flexnav;

TEST(RawChainGenerator, CountsHaveTheSensorScaling) {
  const MemsSpec spec = MemsSpec::icm20948();
  const EarthModel earth;
  RawChainGenerator generator(64, 1000.0, spec, earth, 3);
  const RawScale scale{spec.accel.lsb, spec.gyro.lsb, spec.mag.lsb};
  // The simulator quantises with the scale FlexNav assumes for real data without a raw_scale.
  EXPECT_DOUBLE_EQ(scale.accel_mps2_per_count, RawScale::icm20948().accel_mps2_per_count);
  EXPECT_DOUBLE_EQ(scale.gyro_radps_per_count, RawScale::icm20948().gyro_radps_per_count);
  EXPECT_DOUBLE_EQ(scale.mag_uT_per_count, RawScale::icm20948().mag_uT_per_count);
  for (std::uint64_t i = 0; i < 2000; i += 97) {
    const std::vector<RawCounts> sample = generator.sample(i);
    ASSERT_EQ(sample.size(), 64u);
    for (const RawCounts& c : sample) {
      const ImuSample s = physicalSample(c, scale, 0.0, 0);
      // 1 g within the accelerometer's +-25 mg per-axis offset and +-0.5 % scale error.
      EXPECT_NEAR(s.accel_mps2.norm(), earth.gravity_mps2, 0.06 * earth.gravity_mps2);
      EXPECT_NEAR(std::hypot(c[0], c[1], c[2]), 16384.0, 0.06 * 16384.0);
      // Rocking at most 5 deg at 0.5 Hz (0.27 rad/s) plus the +-5 dps offset per axis (0.15 rad/s).
      EXPECT_LT(s.gyro_radps.norm(), 0.45);
      EXPECT_NEAR(s.mag_uT.norm(), earth.field_uT, 80.0);  // hard iron up to 40 uT per axis
    }
  }
}

TEST(RawChainGenerator, SameSeedSameCounts) {
  const MemsSpec spec = MemsSpec::icm20948();
  RawChainGenerator a(8, 200.0, spec, EarthModel{}, 11), b(8, 200.0, spec, EarthModel{}, 11), c(8, 200.0, spec, EarthModel{}, 12);
  for (std::uint64_t i = 0; i < 10; ++i) {
    const auto sa = a.sample(i);
    EXPECT_EQ(sa, b.sample(i));
    EXPECT_NE(sa, c.sample(i));
  }
  EXPECT_THROW(RawChainGenerator(1, 100.0, MemsSpec::ideal(), EarthModel{}, 1), std::invalid_argument);
}
