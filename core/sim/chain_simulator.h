#pragma once
// Simulates the IMU chain of an instrument in motion: seeded, reproducible, with ground truth
// (sensor poses, the centreline every `centreline_step_mm` of arc, the base pose, and each
// sensor's drawn error parameters).
#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry/centreline.h"
#include "core/sim/earth_model.h"
#include "core/sim/imu_kinematics.h"
#include "core/sim/mems_error_model.h"

namespace flexnav {

struct SimulationSettings {
  double rate_hz = 100.0;
  std::uint64_t seed = 1;
  MemsSpec mems = MemsSpec::icm20948();
  EarthModel earth;
  double centreline_every_s = 0.5;   // truth centreline sampling in time
  double centreline_step_mm = 1.0;   // and along the arc
};

struct TruthPose {
  double t_s;
  int sensor;
  Pose sensor_to_world;
};

struct SensorErrorTruth {
  int sensor;
  Eigen::Matrix3d accel_matrix, gyro_matrix, mag_matrix;
  Eigen::Vector3d accel_bias_mps2, gyro_bias_radps, mag_bias_uT;  // initial values
};

struct SimulationResult {
  std::vector<ImuSample> imu;            // time-major, then sensor order
  std::vector<TruthPose> poses;          // one per IMU sample
  std::vector<TruthCentreline> centrelines;
  std::vector<std::pair<double, Pose>> base_poses;  // arc 0 over time, one per sample time
  std::vector<SensorErrorTruth> sensor_errors;
  int saturated_samples = 0;
  int sample_times = 0;
};

/// The true pose of `sensor` (of `sensors`) at the sample nearest `t_s` of a run at `rate_hz`;
/// null past the run's end.
const TruthPose* truePoseAt(const SimulationResult& result, double rate_hz, int sensors, int sensor, double t_s);

/// The memory a simulation of `duration_s` takes at its peak, from its size alone: its samples and
/// their true poses, the truth centrelines, and the text of imu.csv, which its writer holds whole.
double simulationBytes(double duration_s, const InstrumentConfig& instrument, const SimulationSettings& settings);

/// Throws std::invalid_argument "simulating 4000 Hz x 3600 s x 32 sensors (...) needs 212 GB, over
/// the 4 GB limit" when simulationBytes() is over kMemoryLimit_bytes (core/common/memory_bound.h).
void checkSimulationBound(double duration_s, const InstrumentConfig& instrument, const SimulationSettings& settings);

/// Runs the simulation over the motion's duration, once checkSimulationBound() passed.
/// `progress(fraction)` is called now and then.
SimulationResult simulateChain(const InstrumentMotion& motion, const InstrumentConfig& instrument,
                               const SimulationSettings& settings,
                               const std::function<void(double)>& progress = {});

/// The centreline at time t, every `step_mm` from arc 0 to the tip (tip included).
std::vector<CentrelinePoint> sampleCentreline(const InstrumentMotion& motion, double length_mm,
                                              double t_s, double step_mm);

}  // namespace flexnav
