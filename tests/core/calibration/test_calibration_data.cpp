// Calibration on real data (a hand-rotated accelerometer) and on a simulated chain with known
// errors, through the same file readers the command line uses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <Eigen/Dense>

#include "core/calibration/chain_calibration.h"
#include "core/sim/calibration_truth.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/imu_csv.h"
#include "io/files/instrument_json.h"

using namespace flexnav;

namespace {
const std::string kResources = std::string(FLEXNAV_SOURCE_DIR) + "/resources/";

std::vector<Eigen::Vector3d> ckAccelerometer() {
  return readTriads(CsvTable::read(kResources + "calibration/ck_acc_log.csv"), {"ax", "ay", "az"});
}

TriadCalibrationReport fitCk(EllipsoidModel model, bool static_only) {
  TriadCalibrationSettings s;
  s.model = model;
  s.kind = SensorKind::kAccelerometer;
  s.reference_norm = 1.0;  // the data are in g
  s.static_only = static_only;
  return calibrateTriad(ckAccelerometer(), s);
}

Eigen::Matrix3d symmetricFactor(const Eigen::Matrix3d& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c.transpose() * c);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
}
}  // namespace

TEST(CalibrationOnRealData, HandRotatedAccelerometerMeetsTheAlgebraicFloor) {
  const TriadCalibrationReport full = fitCk(EllipsoidModel::kFull, false);
  const TriadCalibrationReport paper = fitCk(EllipsoidModel::kPaper, false);
  EXPECT_EQ(full.samples_used, 16000);
  EXPECT_NEAR(full.rms_norm_error_rel_raw, 0.0158, 0.0001);  // 1.58 % before
  EXPECT_LE(full.rms_norm_error_rel, 0.00395);                // what an algebraic full fit reaches
  EXPECT_LE(full.rms_norm_error_rel, full.algebraic_rms_norm_error_rel + 1e-6);
  EXPECT_LE(paper.rms_norm_error_rel, 0.0040);
  EXPECT_TRUE(full.converged && paper.converged);
  // Offsets of a few hundredths of g, gains within half a percent of 1.
  EXPECT_NEAR(full.calibration.offset.x(), -0.0205, 0.001);
  EXPECT_NEAR(full.calibration.offset.y(), 0.0085, 0.001);
  EXPECT_NEAR(full.calibration.offset.z(), 0.0153, 0.001);
  EXPECT_LT((full.calibration.matrix - Eigen::Matrix3d::Identity()).norm(), 0.01);
}

TEST(CalibrationOnRealData, StillSamplesOnlyByDefault) {
  const TriadCalibrationReport still = fitCk(EllipsoidModel::kFull, true);
  EXPECT_GT(still.samples_used, 5000);
  EXPECT_LT(still.samples_used, 16000);
  EXPECT_LT(still.rms_norm_error_rel, 0.0030);      // the steadiest samples fit best
  EXPECT_LT(still.rms_norm_error_rel_all, 0.0040);  // and the result holds on every sample
}

TEST(ChainCalibration, SimulatedChainRecoversEverySensorsErrors) {
  const InstrumentConfig scope = makeUniformChain("chain", 600.0, 10.0, 6, 100.0, 50.0);
  const auto tumble = makeCalibrationScenario(scope, 120.0, 21);
  SimulationSettings settings;  // ICM-20948-class errors
  settings.seed = 21;
  const SimulationResult sim = simulateChain(*tumble, scope, settings);
  std::map<int, std::vector<ImuSample>> per_sensor;
  for (const auto& s : sim.imu) per_sensor[s.sensor].push_back(s);
  // The truth is each sensor's bias at t = 0; its random walk (1e-4 m/s^2 and 2e-5 rad/s per
  // sqrt(s)) moves the mean over 120 s by sigma * sqrt(T / 3): 6e-4 m/s^2, 1.3e-4 rad/s per axis.
  const double accel_walk = 3.0 * 1e-4 * std::sqrt(40.0) * std::sqrt(3.0);
  const double gyro_walk = 3.0 * 2e-5 * std::sqrt(40.0) * std::sqrt(3.0);
  for (const SensorErrorTruth& truth : sim.sensor_errors) {
    const SensorCalibrationReport r = calibrateSensor(per_sensor[truth.sensor], kStandardGravity_mps2, 25);
    const Eigen::Matrix3d accel_inverse = truth.accel_matrix.inverse();
    EXPECT_LT((r.accel.calibration.offset - truth.accel_bias_mps2).norm(), 0.01 * truth.accel_bias_mps2.norm() + accel_walk);
    EXPECT_LT((r.accel.calibration.matrix - symmetricFactor(accel_inverse)).norm(),
              0.05 * (accel_inverse - Eigen::Matrix3d::Identity()).norm());
    EXPECT_LT((r.mag.calibration.offset - truth.mag_bias_uT).norm(), 0.01 * truth.mag_bias_uT.norm());
    EXPECT_LT((r.gyro.bias_radps - truth.gyro_bias_radps).norm(), gyro_walk);
    EXPECT_NEAR(r.dip_deg, 65.0, 1.0);
    EXPECT_NEAR(r.field_uT, 50.0, 2.5);  // normalised: the raw ellipsoid's mean radius
    EXPECT_LT(r.accel.rms_norm_error_rel, 0.005);
  }
}

TEST(ChainCalibration, TheCalibratedMagnitudesAgainstTheTruthAreFarCloser) {
  const InstrumentConfig scope = makeUniformChain("chain", 600.0, 10.0, 4, 100.0, 50.0);
  SimulationSettings settings;
  settings.seed = 5;
  const SimulationResult sim = simulateChain(*makeCalibrationScenario(scope, 60.0, 5), scope, settings);
  const auto errors = calibrationErrorsAgainstTruth(calibrateChainReports(bySensor(sim.imu), kStandardGravity_mps2, 25),
                                                    sim.sensor_errors, kStandardGravity_mps2, 50.0);
  ASSERT_EQ(errors.size(), 4u);
  for (const SensorCalibrationError& e : errors) {
    EXPECT_GT(e.raw_accel_norm_rel, 0.01);  // ICM-20948 class: offsets of 0.1-0.5 m/s^2, gains of 1-3 %
    EXPECT_LT(e.accel_norm_rel, 0.002);
    EXPECT_LT(e.accel_norm_rel, e.raw_accel_norm_rel / 10.0);
    EXPECT_GT(e.raw_mag_norm_rel, 0.1);     // hard iron of tens of uT in a 50 uT field
    EXPECT_LT(e.mag_norm_rel, 0.01);
    EXPECT_LT(e.gyro_bias_dps, 0.05);
    EXPECT_LT(e.gyro_bias_dps, e.raw_gyro_bias_dps / 10.0);
  }
  std::vector<SensorCalibrationReport> stranger(1);
  stranger[0].sensor = 99;
  EXPECT_THROW(calibrationErrorsAgainstTruth(stranger, sim.sensor_errors, kStandardGravity_mps2, 50.0), std::invalid_argument);
}

TEST(CalibrationFiles, TriadAndChainFilesReadBack) {
  const TriadCalibrationReport full = fitCk(EllipsoidModel::kFull, true);
  const auto dir = std::filesystem::temp_directory_path() / ("flexnav_cal_" + std::to_string(::getpid()));
  prepareOutputFolder(dir.string());
  const std::string triad = (dir / "acc.json").string();
  writeFileAtomically(triad, triadCalibrationJson(full).dump(2));
  const EllipsoidCalibration back = readTriadCalibration(triad);
  EXPECT_EQ(back.model, EllipsoidModel::kFull);
  EXPECT_LT((back.matrix - full.calibration.matrix).norm(), 1e-12);
  const nlohmann::json chain = {{"sensors", {{{"id", 3}, {"accel", triadCalibrationJson(full)},
                                              {"gyro", gyroBiasJson(GyroBiasEstimate{})}, {"mag", triadCalibrationJson(full)}}}}};
  writeFileAtomically((dir / "chain.json").string(), chain.dump());
  const auto loaded = readChainCalibration((dir / "chain.json").string());
  ASSERT_EQ(loaded.count(3), 1u);
  EXPECT_LT((loaded.at(3).accel.offset - full.calibration.offset).norm(), 1e-12);
  writeFileAtomically((dir / "broken.json").string(), "{\"model\": \"full\"}");
  EXPECT_THROW(readTriadCalibration((dir / "broken.json").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}
