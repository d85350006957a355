#pragma once
// Orientation inputs and outputs as CSV: 9-axis samples in the BROAD layout
// t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z (s, rad/s, m/s^2, uT), reference
// quaternions opt_qw..opt_qz with the `movement` flag, estimates t,qw,qx,qy,qz and positions
// t,x_mm,y_mm,z_mm,at_rest.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"
#include "core/orientation/trajectory.h"
#include "io/files/csv_table.h"

namespace flexnav {

std::vector<ImuSample> readNineAxis(const CsvTable& table);

struct OrientationReference {
  std::vector<Eigen::Quaterniond> orientation;  // NaN where the optical markers were lost
  std::vector<bool> counts;                     // the movement flag
};
OrientationReference readOrientationReference(const CsvTable& table);

std::vector<Eigen::Quaterniond> readQuaternions(const CsvTable& table);  // qw,qx,qy,qz
/// t,qw,qx,qy,qz, one row per sample.
std::string quaternionCsv(const std::vector<ImuSample>& samples, const std::vector<Eigen::Quaterniond>& orientation);
void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryPoint>& points);

}  // namespace flexnav
