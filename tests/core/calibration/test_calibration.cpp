#include <gtest/gtest.h>

#include "tests/error_text.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "core/calibration/gyro_bias.h"
#include "core/calibration/mag_alignment.h"
#include "core/calibration/still_detector.h"
#include "core/calibration/triad_calibration.h"
#include "core/common/units.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

// Samples of a distorted sensor: raw = distortion * (reference * direction) + offset + noise.
struct Synthetic {
  Eigen::Matrix3d distortion;
  Eigen::Vector3d offset;
  std::vector<Eigen::Vector3d> raw;
};

Eigen::Vector3d randomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Synthetic synthetic(const Eigen::Matrix3d& distortion, const Eigen::Vector3d& offset, double reference,
                    double noise, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Synthetic s{distortion, offset, {}};
  for (int i = 0; i < count; ++i)
    s.raw.push_back(distortion * (reference * randomDirection(rng)) + offset + Eigen::Vector3d(n(rng), n(rng), n(rng)));
  return s;
}

// A norm-only fit sees the calibration matrix up to a rotation: compare rotation-free factors.
Eigen::Matrix3d symmetricFactor(const Eigen::Matrix3d& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c.transpose() * c);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
}

TriadCalibrationSettings settingsFor(EllipsoidModel model, double reference) {
  TriadCalibrationSettings s;
  s.model = model;
  s.reference_norm = reference;
  s.static_only = false;
  return s;
}

}  // namespace

TEST(TriadCalibration, FullModelRecoversOffsetAndMatrixTo1PercentOfTheirErrors) {
  // An ICM-20948-class accelerometer in m/s^2: +-2 % cross-axis, +-0.5 % gain, ~25 mg offset,
  // 230 ug/sqrt(Hz) at 100 Hz; 10,000 samples. A symmetric distortion (e.g. soft iron) is
  // fully identifiable from norms.
  Eigen::Matrix3d distortion;
  distortion << 1.004, 0.015, -0.012, 0.015, 0.996, 0.02, -0.012, 0.02, 1.003;
  const Eigen::Vector3d offset(0.21, -0.17, 0.24);
  const double g = kStandardGravity_mps2;
  const Synthetic s = synthetic(distortion, offset, g, 230e-6 * g * 10.0, 10000, 1);
  const TriadCalibrationReport r = calibrateTriad(s.raw, settingsFor(EllipsoidModel::kFull, g));
  const Eigen::Matrix3d truth = symmetricFactor(distortion.inverse());
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.calibration.offset - offset).norm(), 0.01 * offset.norm());
  EXPECT_LT((r.calibration.matrix - truth).norm(), 0.01 * (truth - Eigen::Matrix3d::Identity()).norm());
  EXPECT_LT(r.rms_norm_error_rel, 0.0025);  // the noise floor: 0.0226 / 9.81
  EXPECT_GT(r.rms_norm_error_rel_raw, 0.01);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(TriadCalibration, GeneralDistortionIsRecoveredUpToARotation) {
  // Cross-axis terms that are not symmetric include a small rotation of the axes, which norms
  // cannot see: the fit recovers the rotation-free factor of the inverse distortion.
  Eigen::Matrix3d distortion;
  distortion << 1.004, 0.015, -0.012, -0.018, 0.996, 0.02, 0.01, -0.016, 1.003;
  const Eigen::Vector3d offset(0.21, -0.17, 0.24);
  const double g = kStandardGravity_mps2;
  const Synthetic s = synthetic(distortion, offset, g, 230e-6 * g * 10.0, 10000, 11);
  const TriadCalibrationReport r = calibrateTriad(s.raw, settingsFor(EllipsoidModel::kFull, g));
  const Eigen::Matrix3d inverse = distortion.inverse();
  EXPECT_LT((r.calibration.offset - offset).norm(), 0.01 * offset.norm());
  EXPECT_LT((r.calibration.matrix - symmetricFactor(inverse)).norm(), 0.01 * (inverse - Eigen::Matrix3d::Identity()).norm());
  // Calibrated norms are right whatever the rotation.
  EXPECT_LT(r.rms_norm_error_rel, 0.0025);
}

TEST(TriadCalibration, PaperModelRecoversOffsetsAndGains) {
  const Eigen::Vector3d gains(1.03, 0.97, 1.01);
  const Eigen::Vector3d offset(-40.0, 25.0, 12.0);  // a magnetometer in uT, 50 uT field
  const Synthetic s = synthetic(gains.asDiagonal(), offset, 50.0, 0.3, 10000, 2);
  const TriadCalibrationReport r = calibrateTriad(s.raw, settingsFor(EllipsoidModel::kPaper, 50.0));
  EXPECT_LT((r.calibration.offset - offset).norm(), 0.01 * offset.norm());
  const Eigen::Vector3d truth = gains.cwiseInverse();
  const Eigen::Vector3d fitted = r.calibration.matrix.diagonal();
  EXPECT_LT((fitted - truth).norm(), 0.01 * (truth - Eigen::Vector3d::Ones()).norm());
  EXPECT_EQ(r.calibration.matrix(0, 1), 0.0);
}

TEST(TriadCalibration, NormalisedWhenTheFieldIsUnknown) {
  const Synthetic s = synthetic(Eigen::Matrix3d::Identity() * 1.1, {3, 4, 5}, 48.0, 0.2, 3000, 3);
  TriadCalibrationSettings settings = settingsFor(EllipsoidModel::kFull, 0.0);
  const TriadCalibrationReport r = calibrateTriad(s.raw, settings);
  EXPECT_NEAR(r.calibration.reference_norm, 48.0 * 1.1, 0.1);  // the raw field magnitude
  EXPECT_NEAR(r.calibration.matrix.determinant(), 1.0, 1e-3);
}

TEST(TriadCalibration, RefusesDataThatCannotDetermineTheModel) {
  const auto fit = [](const std::vector<Eigen::Vector3d>& raw) {
    return [raw] { calibrateTriad(raw, settingsFor(EllipsoidModel::kFull, 1.0)); };
  };
  EXPECT_NE(errorOf(fit({})).find("no samples"), std::string::npos);
  std::vector<Eigen::Vector3d> good = synthetic(Eigen::Matrix3d::Identity(), {0, 0, 0}, 1.0, 0.001, 500, 4).raw;
  std::vector<Eigen::Vector3d> with_nan = good;
  with_nan[17].y() = NAN;
  EXPECT_NE(errorOf(fit(with_nan)).find("sample 18 is not a number"), std::string::npos);
  EXPECT_NE(errorOf(fit({good.begin(), good.begin() + 12})).find("too few samples"), std::string::npos);

  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 0.002);
  std::vector<Eigen::Vector3d> one_orientation, one_plane, small_cap;
  for (int i = 0; i < 500; ++i) {
    one_orientation.push_back(Eigen::Vector3d(0.1, -0.2, 0.97) + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const double a = 0.0126 * i;
    one_plane.push_back(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0) + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const Eigen::Vector3d d = randomDirection(rng);
    small_cap.push_back((Eigen::Vector3d(0, 0, 1) + 0.25 * Eigen::Vector3d(d.x(), d.y(), 0)).normalized());
  }
  for (const auto* data : {&one_orientation, &one_plane, &small_cap}) {
    const std::string error = errorOf(fit(*data));
    EXPECT_NE(error.find("rotate the sensor through more orientations"), std::string::npos)
        << (data == &one_orientation ? "one orientation: " : data == &one_plane ? "one plane: " : "cap: ") << error;
  }
  EXPECT_NE(errorOf(fit(small_cap)).find("small cap"), std::string::npos);

  std::vector<Eigen::Vector3d> saturated(200, Eigen::Vector3d(2.0, -2.0, 2.0));
  TriadCalibrationSettings clipped = settingsFor(EllipsoidModel::kFull, 1.0);
  clipped.full_scale = 2.0;
  EXPECT_NE(errorOf([&] { calibrateTriad(saturated, clipped); }).find("all samples are saturated"), std::string::npos);
  EXPECT_NE(errorOf([&] { calibrateTriad(saturated, settingsFor(EllipsoidModel::kFull, 1.0)); }).find("saturated"),
            std::string::npos);
}

TEST(TriadCalibration, DropsSaturatedSamplesAndFlagsImplausibleResults) {
  Synthetic s = synthetic(Eigen::Matrix3d::Identity(), {0.02, 0.0, 0.0}, 1.0, 0.002, 3000, 6);
  for (auto& v : s.raw) v = v.cwiseMin(0.9).cwiseMax(-0.9);  // a +-0.9 g range clips the poles
  const TriadCalibrationReport r = calibrateTriad(s.raw, settingsFor(EllipsoidModel::kFull, 1.0));
  EXPECT_GT(r.saturated_dropped, 100);
  EXPECT_LT((r.calibration.offset - Eigen::Vector3d(0.02, 0, 0)).norm(), 0.002);

  TriadCalibrationSettings accel = settingsFor(EllipsoidModel::kFull, 1.0);
  accel.kind = SensorKind::kAccelerometer;
  const Synthetic far = synthetic(Eigen::Vector3d(1.3, 1.0, 1.0).asDiagonal(), {0.4, 0.0, 0.0}, 1.0, 0.002, 3000, 7);
  const TriadCalibrationReport bad = calibrateTriad(far.raw, accel);
  bool offset_flagged = false, gain_flagged = false;
  for (const auto& w : bad.warnings) {
    offset_flagged |= w.find("offset is") != std::string::npos;
    gain_flagged |= w.find("axis gains differ") != std::string::npos;
  }
  EXPECT_TRUE(offset_flagged);
  EXPECT_TRUE(gain_flagged);
}

// Still poses in every direction; the magnetometer's axes turned 1.5 deg from the accelerometer's.
TEST(MagAlignment, RecoversTheRotationBetweenMagnetometerAndAccelerometer) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d up(0, 0, 1), field = Eigen::Vector3d(0, std::cos(65 * kDegToRad), -std::sin(65 * kDegToRad));
  const Eigen::Matrix3d mag_axes = Eigen::AngleAxisd(1.5 * kDegToRad, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> accel, mag;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Quaterniond pose = Eigen::Quaterniond::UnitRandom();
    accel.push_back(pose.conjugate() * up + 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    mag.push_back(mag_axes.transpose() * (pose.conjugate() * field) + 0.005 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
  }
  const MagAlignment a = alignMagnetometer(accel, mag);
  ASSERT_TRUE(a.fitted);
  EXPECT_NEAR(a.rotation_deg, 1.5, 0.05);
  EXPECT_LT(Eigen::AngleAxisd(a.rotation * mag_axes.transpose()).angle() * kRadToDeg, 0.15);  // the rotation itself (0.08)
  EXPECT_NEAR(a.dip_deg, 65.0, 0.05);
  EXPECT_LT(a.dip_std_deg, 0.5);
  // Too few still samples: nothing is fitted, the identity is kept.
  const MagAlignment few = alignMagnetometer({accel.begin(), accel.begin() + 10}, {mag.begin(), mag.begin() + 10});
  EXPECT_FALSE(few.fitted);
  EXPECT_TRUE(few.rotation.isIdentity());
  // A field 20 deg off in half the poses (a magnet nearby) is not taken for the sensor's axes.
  std::vector<Eigen::Vector3d> disturbed = mag;
  const Eigen::Matrix3d away = Eigen::AngleAxisd(20 * kDegToRad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (size_t k = 0; k < disturbed.size(); k += 2) disturbed[k] = away * disturbed[k];
  const MagAlignment bad = alignMagnetometer(accel, disturbed);
  EXPECT_FALSE(bad.fitted);
  EXPECT_TRUE(bad.rotation.isIdentity());
}

TEST(StillDetector, FindsTheHoldsBetweenMoves) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> n(0.0, 0.02);
  std::vector<Eigen::Vector3d> x;
  std::vector<bool> truly_still;
  for (int segment = 0; segment < 10; ++segment)
    for (int i = 0; i < 200; ++i) {
      const bool still = segment % 2 == 0;
      const double a = still ? segment : segment + i / 200.0;
      x.push_back(9.81 * Eigen::Vector3d(std::sin(a), 0.0, std::cos(a)) + Eigen::Vector3d(n(rng), n(rng), n(rng)));
      truly_still.push_back(still);
    }
  const std::vector<bool> found = detectStill(x, {25, 4.0});
  int hits = 0, false_alarms = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    hits += found[i] && truly_still[i];
    false_alarms += found[i] && !truly_still[i];
  }
  EXPECT_GT(hits, 0.9 * 1000);
  EXPECT_LT(false_alarms, 0.05 * 1000);
}

TEST(GyroBias, FromStillPeriodsWithItsUncertainty) {
  std::mt19937_64 rng(9);
  const double sigma = 0.015 * kDegToRad * 10.0;  // 0.015 dps/sqrt(Hz) at 100 Hz
  std::normal_distribution<double> n(0.0, sigma);
  const Eigen::Vector3d bias(0.03, -0.05, 0.012);
  std::vector<Eigen::Vector3d> gyro;
  for (int segment = 0; segment < 6; ++segment)
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d motion = segment % 2 ? Eigen::Vector3d(std::sin(i * 0.05), 0.5, 0.2) : Eigen::Vector3d::Zero();
      gyro.push_back(bias + motion + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    }
  const GyroBiasEstimate e = estimateGyroBias(gyro);
  EXPECT_GT(e.still_samples, 800);
  EXPECT_LT(e.still_samples, 1000);
  EXPECT_NEAR(e.std_error_radps.x(), sigma / std::sqrt(e.still_samples), 0.2 * sigma / std::sqrt(e.still_samples));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.bias_radps[k], bias[k], 4.0 * e.std_error_radps[k]);

  std::vector<Eigen::Vector3d> moving;
  for (int i = 0; i < 500; ++i) moving.push_back(Eigen::Vector3d(std::sin(i * 0.1), std::cos(i * 0.07), 0.3 * i));
  EXPECT_THROW(estimateGyroBias({}), std::invalid_argument);
  std::vector<Eigen::Vector3d> nan_gyro = gyro;
  nan_gyro[3].z() = NAN;
  EXPECT_NE(errorOf([&] { estimateGyroBias(nan_gyro); }).find("sample 4"), std::string::npos);
}

TEST(GyroBias, ItsMagnitudeInDegreesPerSecond) {
  GyroBiasEstimate e;
  e.bias_radps = Eigen::Vector3d(3.0, 0.0, -4.0) * kDegToRad;  // 5 deg/s
  EXPECT_NEAR(biasMagnitude_degps(e), 5.0, 1e-12);
  EXPECT_EQ(biasMagnitude_degps(GyroBiasEstimate{}), 0.0);
}
