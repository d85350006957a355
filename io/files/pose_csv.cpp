#include "io/files/pose_csv.h"

#include <cmath>
#include <stdexcept>

#include "core/common/pose_check.h"
#include "io/files/csv_rows.h"
#include "io/files/csv_table.h"

namespace flexnav {

PoseTrack readPoseTrackCsv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  try {
    const std::vector<size_t> c = table.columns({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
    if (table.rows() == 0) throw std::invalid_argument("no poses");
    std::vector<std::pair<double, Pose>> poses;
    for (size_t r = 0; r < table.rows(); ++r) {
      Eigen::Matrix<double, 8, 1> v;
      for (int k = 0; k < 8; ++k) v[k] = table.value(r, c[k]);
      const Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
      if (!std::isfinite(v[0])) throw std::invalid_argument("row " + std::to_string(r + 1) + ": a value is not finite");
      const PoseFault fault = poseFault(v.segment<3>(1), q);
      if (fault == PoseFault::kNotRigid)
        throw std::invalid_argument("row " + std::to_string(r + 1) + ": the quaternion is not of unit length");
      if (fault != PoseFault::kNone) throw std::invalid_argument("row " + std::to_string(r + 1) + ": " + poseFaultText(fault));
      poses.emplace_back(v[0], Pose{v.segment<3>(1), q.normalized()});
    }
    return PoseTrack(std::move(poses));
  } catch (const std::runtime_error&) {
    throw;  // the table's own errors name the file already
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::string poseTrackCsv(const std::vector<std::pair<double, Pose>>& poses) {
  CsvRows rows("t,x,y,z,qw,qx,qy,qz", poses.size());
  for (const auto& [t, pose] : poses) {
    const Eigen::Quaterniond& q = pose.orientation;
    rows.fixed(t, 6).fixed(pose.position_mm.x(), 4).fixed(pose.position_mm.y(), 4).fixed(pose.position_mm.z(), 4);
    rows.fixed(q.w(), 9).fixed(q.x(), 9).fixed(q.y(), 9).fixed(q.z(), 9);
    rows.endRow();
  }
  return rows.str();
}

}  // namespace flexnav
