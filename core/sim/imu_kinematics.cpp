#include "core/sim/imu_kinematics.h"

#include "core/common/units.h"

namespace flexnav {

namespace {

std::vector<Pose> sensorPoses(const InstrumentMotion& motion, const InstrumentConfig& instrument,
                              const std::vector<double>& arcs, double t_s) {
  std::vector<Pose> poses = motion.segmentFrames(t_s, arcs);
  for (size_t i = 0; i < poses.size(); ++i)
    poses[i].orientation = (poses[i].orientation * instrument.sensors[i].sensor_to_segment).normalized();
  return poses;
}

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

}  // namespace

std::vector<IdealReading> idealReadings(const InstrumentMotion& motion,
                                        const InstrumentConfig& instrument,
                                        const EarthModel& earth, double t_s, double step_s) {
  const std::vector<double> arcs = instrument.sensorArcs_mm();
  const std::vector<Pose> before = sensorPoses(motion, instrument, arcs, t_s - step_s);
  const std::vector<Pose> now = sensorPoses(motion, instrument, arcs, t_s);
  const std::vector<Pose> after = sensorPoses(motion, instrument, arcs, t_s + step_s);
  std::vector<IdealReading> readings(arcs.size());
  for (size_t i = 0; i < arcs.size(); ++i) {
    const Eigen::Quaterniond& q = now[i].orientation;
    // Both increments are taken in the body frame at t: the central difference is O(step^2).
    const Eigen::Vector3d forward = rotationVector(q.conjugate() * after[i].orientation);
    const Eigen::Vector3d backward = rotationVector(q.conjugate() * before[i].orientation);
    const Eigen::Vector3d accel_world_mps2 =
        (after[i].position_mm - 2.0 * now[i].position_mm + before[i].position_mm) /
        (step_s * step_s * kMmPerM);
    readings[i].sensor_to_world = now[i];
    readings[i].gyro_radps = (forward - backward) / (2.0 * step_s);
    readings[i].accel_mps2 = q.conjugate() * (accel_world_mps2 - earth.gravityWorld_mps2());
    readings[i].mag_uT = q.conjugate() * earth.fieldAt_uT(now[i].position_mm);
  }
  return readings;
}

}  // namespace flexnav
