#include "io/files/orientation_csv.h"

#include <cmath>
#include <stdexcept>

#include "io/files/atomic_file.h"
#include "io/files/csv_rows.h"
#include "io/files/sample_limits.h"
#include "io/files/text_format.h"

namespace flexnav {

std::vector<ImuSample> readNineAxis(const CsvTable& table) {
  const std::vector<size_t> c = table.columns(
      {"t", "gyr_x", "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z", "mag_x", "mag_y", "mag_z"});
  std::vector<ImuSample> samples(table.rows());
  for (size_t r = 0; r < table.rows(); ++r) {
    ImuSample& s = samples[r];
    s.t_s = table.value(r, c[0]);
    s.gyro_radps = {table.value(r, c[1]), table.value(r, c[2]), table.value(r, c[3])};
    s.accel_mps2 = {table.value(r, c[4]), table.value(r, c[5]), table.value(r, c[6])};
    s.mag_uT = {table.value(r, c[7]), table.value(r, c[8]), table.value(r, c[9])};
    checkSampleRow(s, table.source(), r, /*field_may_be_missing=*/true);
    if (r > 0 && !(s.t_s > samples[r - 1].t_s))
      throw std::runtime_error(table.source() + ": row " + std::to_string(r + 1) + ": time does not increase");
  }
  if (samples.size() < 2) throw std::runtime_error("need at least 2 samples");
  return samples;
}

OrientationReference readOrientationReference(const CsvTable& table) {
  const std::vector<size_t> c = table.columns({"opt_qw", "opt_qx", "opt_qy", "opt_qz", "movement"});
  OrientationReference ref;
  for (size_t r = 0; r < table.rows(); ++r) {
    ref.orientation.emplace_back(table.value(r, c[0]), table.value(r, c[1]), table.value(r, c[2]), table.value(r, c[3]));
    ref.counts.push_back(table.value(r, c[4]) == 1.0);
  }
  return ref;
}

std::vector<Eigen::Quaterniond> readQuaternions(const CsvTable& table) {
  const std::vector<size_t> c = table.columns({"qw", "qx", "qy", "qz"});
  std::vector<Eigen::Quaterniond> q;
  for (size_t r = 0; r < table.rows(); ++r)
    q.emplace_back(table.value(r, c[0]), table.value(r, c[1]), table.value(r, c[2]), table.value(r, c[3]));
  return q;
}

std::string quaternionCsv(const std::vector<ImuSample>& samples, const std::vector<Eigen::Quaterniond>& q) {
  CsvRows rows("t,qw,qx,qy,qz", q.size());
  for (size_t i = 0; i < q.size(); ++i)
    rows.fixed(samples[i].t_s, 6).fixed(q[i].w(), 9).fixed(q[i].x(), 9).fixed(q[i].y(), 9).fixed(q[i].z(), 9).endRow();
  return rows.str();
}

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryPoint>& points) {
  AtomicFile file(path);
  file.stream() << "t,x_mm,y_mm,z_mm,at_rest\n";
  for (const auto& p : points)
    file.stream() << formatted("%.6f,%.3f,%.3f,%.3f,%d\n", p.t_s, p.position_mm.x(), p.position_mm.y(), p.position_mm.z(),
                               p.at_rest ? 1 : 0);
  file.commit();
}

}  // namespace flexnav
