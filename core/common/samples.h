#pragma once
// Sample and pose types shared by every stage of the pipeline.
#include <map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexnav {

/// One 9-axis sample of one sensor of the chain.
struct ImuSample {
  double t_s = 0.0;
  int sensor = 0;                     // sensor id from the instrument config
  Eigen::Vector3d accel_mps2{0, 0, 0};  // specific force, sensor frame
  Eigen::Vector3d gyro_radps{0, 0, 0};  // angular rate, sensor frame
  Eigen::Vector3d mag_uT{0, 0, 0};      // magnetic field, sensor frame
  bool clipped = false;  // an accelerometer or gyroscope axis held at its range's end (core/common/raw_counts.h)
};

/// Samples of several sensors (time-major, as the simulator and the chain CSV give them) split
/// per sensor id, each in time order.
inline std::map<int, std::vector<ImuSample>> bySensor(const std::vector<ImuSample>& samples) {
  std::map<int, std::vector<ImuSample>> per_sensor;
  for (const ImuSample& s : samples) per_sensor[s.sensor].push_back(s);
  return per_sensor;
}

/// The period before sample i (for sample 0, the one after it). Needs >= 2 samples.
inline double samplePeriod_s(const std::vector<ImuSample>& samples, size_t i) {
  return i == 0 ? samples[1].t_s - samples[0].t_s : samples[i].t_s - samples[i - 1].t_s;
}

/// How many samples from the start fall within the first `seconds` (the still start, eq. 2).
inline int samplesWithin(const std::vector<ImuSample>& samples, double seconds) {
  int n = 0;
  while (n < static_cast<int>(samples.size()) && samples[n].t_s - samples[0].t_s < seconds) ++n;
  return n;
}

/// A rigid pose: position in mm and an orientation that rotates local vectors
/// into the parent frame (quaternion w, x, y, z).
struct Pose {
  Eigen::Vector3d position_mm{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Vector3d transformPoint(const Eigen::Vector3d& local_mm) const {
    return position_mm + orientation * local_mm;
  }
  Pose compose(const Pose& child) const {
    return {transformPoint(child.position_mm), (orientation * child.orientation).normalized()};
  }
  /// The same pose as a transform from the local frame into the parent's.
  Eigen::Isometry3d isometry() const { return Eigen::Translation3d(position_mm) * orientation; }
};

/// One point of a sampled centreline.
struct CentrelinePoint {
  double arc_mm = 0.0;
  Eigen::Vector3d position_mm{0, 0, 0};
};

}  // namespace flexnav
