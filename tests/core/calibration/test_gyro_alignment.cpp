// The gyroscope's matrix from the turns between a calibration recording's holds
// (core/calibration/gyro_alignment.h): against the simulator's drawn errors, on real data that
// holds still only twice, and on recordings it must refuse.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/calibration/chain_calibration.h"
#include "core/calibration/still_detector.h"
#include "core/common/units.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/orientation_csv.h"

using namespace flexnav;

namespace {

struct Tumble {
  SimulationResult sim;
  std::map<int, std::vector<ImuSample>> per_sensor;
};

Tumble simulatedTumble(double seconds, std::uint64_t seed) {
  const InstrumentConfig scope = makeUniformChain("chain", 600.0, 10.0, 6, 100.0, 50.0);
  SimulationSettings settings;  // ICM-20948-class errors
  settings.seed = seed;
  Tumble t{simulateChain(*makeCalibrationScenario(scope, seconds, seed), scope, settings), {}};
  for (const ImuSample& s : t.sim.imu) t.per_sensor[s.sensor].push_back(s);
  return t;
}

// What the gyroscope's matrix should be: the true rate in the calibrated accelerometer's axes.
Eigen::Matrix3d trueGyroMatrix(const SensorCalibrationReport& r, const SensorErrorTruth& truth) {
  return r.accel.calibration.matrix * truth.accel_matrix * truth.gyro_matrix.inverse();
}

// The alignment from a recording calibrated by `c` (its gyroscope matrix left out), each sample's
// rate or field spoilt by `spoil` first.
auto unspoilt = [](double, Eigen::Vector3d&, Eigen::Vector3d&) {};

template <typename Spoil = decltype(unspoilt)>
GyroAlignment alignWith(const std::vector<ImuSample>& samples, const SensorCalibration& c, Spoil spoil = unspoilt) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> rates, accel, mag, raw_accel;
  for (const ImuSample& s : samples) {
    Eigen::Vector3d rate = s.gyro_radps - c.gyro_bias_radps, field = c.mag.apply(s.mag_uT);
    spoil(s.t_s, rate, field);
    t.push_back(s.t_s);
    rates.push_back(rate);
    accel.push_back(c.accel.apply(s.accel_mps2));
    mag.push_back(field);
    raw_accel.push_back(s.accel_mps2);
  }
  return alignGyroscope(t, rates, accel, mag, detectStill(raw_accel));
}

SensorCalibration biasOnly(const Eigen::Vector3d& bias) { return {{}, {}, bias}; }

SensorCalibration withoutGyroMatrix(const SensorCalibrationReport& r) {
  return {r.accel.calibration, r.mag.calibration, r.gyro.bias_radps};
}

}  // namespace

TEST(GyroAlignment, AFieldTurnedDuringSomeHoldsLeavesTheirTurnsOut) {
  const Tumble tumble = simulatedTumble(60.0, 21);
  const SensorErrorTruth& truth = tumble.sim.sensor_errors.front();
  const std::vector<ImuSample>& samples = tumble.per_sensor.at(truth.sensor);
  const SensorCalibrationReport r = calibrateSensor(samples, kStandardGravity_mps2, 25);
  const Eigen::AngleAxisd magnet(40.0 * kDegToRad, Eigen::Vector3d(0.3, 0.5, 0.8).normalized());
  const GyroAlignment a = alignWith(samples, withoutGyroMatrix(r), [&](double t, Eigen::Vector3d&, Eigen::Vector3d& field) {
    if (t > 10.0 && t < 20.0) field = magnet * field;  // a magnet beside the fixture for 10 s
  });
  ASSERT_TRUE(a.fitted);
  EXPECT_GT(a.misfit_before_deg, 10.0);
  EXPECT_GE(a.turns_dropped, 2);  // the turns into and out of the disturbed holds, and those within
  EXPECT_LE(a.turns_dropped, 5);
  EXPECT_LT(a.misfit_after_deg, 0.2);
  EXPECT_LT((a.matrix - trueGyroMatrix(r, truth)).norm(), 0.003);  // 0.012 before the turns were dropped
}

TEST(GyroAlignment, RatesClippedInEveryTurnKeepTheIdentity) {
  const Tumble tumble = simulatedTumble(60.0, 21);
  const std::vector<ImuSample>& samples = tumble.per_sensor.begin()->second;
  const SensorCalibrationReport r = calibrateSensor(samples, kStandardGravity_mps2, 25);
  const GyroAlignment a = alignWith(samples, withoutGyroMatrix(r), [](double, Eigen::Vector3d& rate, Eigen::Vector3d&) {
    rate = rate.cwiseMax(-1.0).cwiseMin(1.0);  // a range of 57 deg/s: every turn is faster
  });
  EXPECT_FALSE(a.fitted);
  EXPECT_EQ(a.matrix, Eigen::Matrix3d::Identity());
}

TEST(GyroAlignment, SimulatedTumbleFindsEachGyroscopeInItsAccelerometersAxes) {
  const Tumble tumble = simulatedTumble(120.0, 21);
  for (const SensorErrorTruth& truth : tumble.sim.sensor_errors) {
    const SensorCalibrationReport r = calibrateSensor(tumble.per_sensor.at(truth.sensor), kStandardGravity_mps2, 25);
    const GyroAlignment& a = r.gyro_alignment;
    const Eigen::Matrix3d expected = trueGyroMatrix(r, truth);
    ASSERT_TRUE(a.fitted) << "sensor " << truth.sensor;
    EXPECT_GE(a.turns, 25);
    // Sensitivity +-1.5 % and cross-axis +-2 %: the identity is 2 to 6 % off; the fit 0.1 % or better.
    EXPECT_GT((Eigen::Matrix3d::Identity() - expected).norm(), 0.02);
    EXPECT_LT((a.matrix - expected).norm(), 0.003);
    EXPECT_GT(a.misfit_before_deg, 0.8);  // the held directions after a turn, integrated with the identity
    EXPECT_LT(a.misfit_after_deg, 0.3);
    EXPECT_GT(a.rotation_deg, 0.2);
    EXPECT_LT(a.rotation_deg, 3.0);
    EXPECT_LT(a.max_scale_error, 0.05);
    // What the pipeline applies: the calibrated rate of a true turn is that turn in the accelerometer's axes.
    const SensorCalibration applied = calibrateChain({{truth.sensor, tumble.per_sensor.at(truth.sensor)}}, kStandardGravity_mps2, 25).at(truth.sensor);
    ImuSample raw;
    raw.gyro_radps = truth.gyro_matrix * Eigen::Vector3d(0.5, -0.2, 0.3) + r.gyro.bias_radps;
    const Eigen::Vector3d in_accel_axes = r.accel.calibration.matrix * truth.accel_matrix * Eigen::Vector3d(0.5, -0.2, 0.3);
    EXPECT_LT((applied.apply(raw).gyro_radps - in_accel_axes).norm(), 0.002);
  }
}

TEST(GyroAlignment, TooFewTurnsKeepTheIdentity) {
  const Tumble tumble = simulatedTumble(60.0, 5);
  std::vector<ImuSample> samples;  // its first 12 s: a 3 s still start, then only 2 or 3 turns
  for (const ImuSample& s : tumble.per_sensor.begin()->second)
    if (s.t_s < 12.0) samples.push_back(s);
  const GyroAlignment a = alignWith(samples, biasOnly(tumble.sim.sensor_errors.front().gyro_bias_radps));
  EXPECT_FALSE(a.fitted);
  EXPECT_LT(a.turns, 6);
  EXPECT_EQ(a.matrix, Eigen::Matrix3d::Identity());
}

TEST(GyroAlignment, RatesInTheWrongUnitsKeepTheIdentity) {
  const Tumble tumble = simulatedTumble(60.0, 5);
  const std::vector<ImuSample>& samples = tumble.per_sensor.begin()->second;
  const GyroAlignment wrong = alignWith(samples, biasOnly(tumble.sim.sensor_errors.front().gyro_bias_radps),
                                       [](double, Eigen::Vector3d& rate, Eigen::Vector3d&) { rate *= 1.3; });  // a wrong full scale
  EXPECT_FALSE(wrong.fitted);
  EXPECT_GT(wrong.misfit_before_deg, 5.0);
  EXPECT_EQ(wrong.matrix, Eigen::Matrix3d::Identity());
  EXPECT_THROW(alignGyroscope({0.0, 0.01}, {Eigen::Vector3d::Zero()}, {}, {}, {}), std::invalid_argument);
}

TEST(GyroAlignment, RealDataThatHoldsStillOnlyAtItsEndsIsNotFitted) {
  // BROAD trial 01: the IMU rests at the start and the end and turns slowly in between, which
  // the accelerometer alone would take for still. No hold may come of the slow turn.
  const std::vector<ImuSample> samples =
      readNineAxis(CsvTable::read(std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad/01_undisturbed_slow_rotation_A.csv"));
  ASSERT_GT(samples.size(), 5000u);
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < 500; ++i) bias += samples[i].gyro_radps / 500.0;
  const GyroAlignment a = alignWith(samples, biasOnly(bias));
  EXPECT_FALSE(a.fitted);
  EXPECT_LE(a.turns, 2);
  EXPECT_EQ(a.matrix, Eigen::Matrix3d::Identity());
}

TEST(GyroAlignment, TheChainFileCarriesTheMatrixAndOlderFilesReadAsTheIdentity) {
  const Tumble tumble = simulatedTumble(60.0, 9);
  const std::vector<SensorCalibrationReport> reports = calibrateChainReports(tumble.per_sensor, kStandardGravity_mps2, 25);
  const auto dir = std::filesystem::temp_directory_path() / ("flexnav_gyro_" + std::to_string(::getpid()));
  prepareOutputFolder(dir.string());
  nlohmann::json chain = chainCalibrationJson(reports, "tumble", kStandardGravity_mps2);
  writeFileAtomically((dir / "chain.json").string(), chain.dump());
  const auto loaded = readChainCalibration((dir / "chain.json").string());
  for (const SensorCalibrationReport& r : reports) {
    EXPECT_TRUE(r.gyro_alignment.fitted);
    EXPECT_LT((loaded.at(r.sensor).gyro_matrix - r.gyro_alignment.matrix).norm(), 1e-9);
  }
  for (nlohmann::json& s : chain["sensors"]) s["gyro"].erase("matrix");
  writeFileAtomically((dir / "older.json").string(), chain.dump());
  EXPECT_EQ(readChainCalibration((dir / "older.json").string()).begin()->second.gyro_matrix, Eigen::Matrix3d::Identity());
  chain["sensors"][0]["gyro"]["matrix"] = {{1, 0, 0}, {0, 1, 0}};
  writeFileAtomically((dir / "two_rows.json").string(), chain.dump());
  EXPECT_THROW(readChainCalibration((dir / "two_rows.json").string()), std::runtime_error);
  chain["sensors"][0]["gyro"]["matrix"] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  writeFileAtomically((dir / "singular.json").string(), chain.dump());
  EXPECT_THROW(readChainCalibration((dir / "singular.json").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}
