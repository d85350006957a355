#pragma once
// One sensor turning about a fixed axis without moving its position: the slow rotations a scope's
// sensors make (a handle twisted slowly, a bend forming, a pause that drifts), which a rest
// detector can take for rest. Readings are exact (gyro: the mean rate over each sample period) or
// carry the datasheet's noise and a constant gyro bias, what a calibrated sensor still has. Any
// other motion of a sensor that stays in place can be given as its orientation over time.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"
#include "core/sim/earth_model.h"

namespace flexnav {

struct SensorRotationCase {
  std::string name;
  Eigen::Vector3d axis_world;                 // unit, ENU
  std::function<double(double t_s)> angle_deg;  // about the axis; 0 over the still start
  double duration_s = 0.0;
};

struct SensorNoise {
  bool datasheet_noise = false;  // the ICM-20948's noise densities and int16 LSBs (core/sim/mems_error_model.h)
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
};

struct SensorRecording {
  std::vector<ImuSample> samples;
  std::vector<Eigen::Quaterniond> truth;  // sensor to ENU, one per sample
};

/// The sensor's orientation (sensor to ENU) at each time from 0 to `duration_s`, sampled at `rate_hz`.
SensorRecording simulateSensorMotion(const std::function<Eigen::Quaterniond(double t_s)>& orientation, double duration_s,
                                     double rate_hz, const SensorNoise& noise, std::uint64_t seed,
                                     const EarthModel& earth = {});

SensorRecording simulateSensorRotation(const SensorRotationCase& c, const Eigen::Quaterniond& start, double rate_hz,
                                       const SensorNoise& noise, std::uint64_t seed, const EarthModel& earth = {});

/// The slow-rotation suite: about a horizontal, a tilted (45 deg) and the vertical axis, each of
/// steady rotations at 0.5, 2 and 5 deg/s for 60 s, a roll of +-34 deg with a 37 s period, and a
/// 10 deg turn over 5 s followed by a minute still; every case starts with `still_s` at rest.
std::vector<SensorRotationCase> slowRotationSuite(double still_s = 5.0);

}  // namespace flexnav
