#include <gtest/gtest.h>

#include <cmath>

#include "core/common/units.h"
#include "core/sim/mems_error_model.h"

using namespace flexnav;

TEST(MemsErrorModel, DrawsWithinDatasheetBoundsAndIsSeeded) {
  const MemsSpec spec = MemsSpec::icm20948();
  std::mt19937_64 a(7), b(7), c(8);
  const TriadErrors ea(spec.gyro, a), eb(spec.gyro, b), ec(spec.gyro, c);
  EXPECT_EQ(ea.initialBias(), eb.initialBias());
  EXPECT_NE(ea.initialBias(), ec.initialBias());
  EXPECT_LE(ea.initialBias().cwiseAbs().maxCoeff(), 5.0 * kDegToRad);
  const Eigen::Matrix3d m = ea.matrix();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(m(i, i) - 1.0), 0.015);
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        EXPECT_LE(std::abs(m(i, j)), 0.02);
      }
  }
}

TEST(MemsErrorModel, NoiseQuantisationAndSaturation) {
  const MemsSpec spec = MemsSpec::icm20948();
  std::mt19937_64 rng(3);
  TriadErrors accel(spec.accel, rng);
  const double rate = 100.0;
  const Eigen::Vector3d truth(0.0, 0.0, kStandardGravity_mps2);
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    bool saturated = false;
    const Eigen::Vector3d x = accel.measure(truth, rate, rng, &saturated);
    EXPECT_FALSE(saturated);
    // Every output is a whole number of LSB (int16 counts).
    for (int k = 0; k < 3; ++k) {
      const double counts = x[k] / spec.accel.lsb;
      ASSERT_NEAR(counts, std::round(counts), 1e-6);
    }
    sum += x;
    sum_sq += x.cwiseProduct(x);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sigma = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  const double expected = spec.accel.noise_density * std::sqrt(rate);  // 0.0226 m/s^2
  // The bias walk adds a little spread over 200 s; quantisation (0.0006 m/s^2) is negligible.
  EXPECT_NEAR(sigma.x(), expected, 0.1 * expected);
  EXPECT_NEAR(sigma.y(), expected, 0.1 * expected);
  // The mean is the scaled truth plus the drawn bias.
  const Eigen::Vector3d model = accel.matrix() * truth + accel.initialBias();
  EXPECT_LT((mean - model).norm(), 0.01);

  TriadErrors gyro(spec.gyro, rng);
  bool saturated = false;
  const Eigen::Vector3d fast = gyro.measure({20.0, 0.0, 0.0}, rate, rng, &saturated);  // > 500 dps
  EXPECT_TRUE(saturated);
  EXPECT_NEAR(fast.x(), 500.0 * kDegToRad, spec.gyro.lsb);
}

TEST(MemsErrorModel, IdealSpecChangesNothing) {
  std::mt19937_64 rng(1);
  TriadErrors ideal(MemsSpec::ideal().mag, rng);
  const Eigen::Vector3d truth(12.3456789, -40.0, 7.0);
  EXPECT_EQ(ideal.measure(truth, 100.0, rng, nullptr), truth);
}
