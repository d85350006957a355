#include "io/files/imu_csv.h"

#include <cmath>
#include <stdexcept>

#include "io/files/sample_limits.h"

namespace flexnav {

namespace {
constexpr int kMaxSensorId = 1000000;  // far beyond any chain (the wire protocol carries at most 64)
}  // namespace

std::vector<Eigen::Vector3d> readTriads(const CsvTable& table, const std::vector<std::string>& columns) {
  if (columns.size() != 3) throw std::invalid_argument("--columns needs three names, e.g. ax,ay,az");
  const std::vector<size_t> c = table.columns(columns);
  std::vector<Eigen::Vector3d> triads(table.rows());
  for (size_t r = 0; r < table.rows(); ++r) {
    triads[r] = {table.value(r, c[0]), table.value(r, c[1]), table.value(r, c[2])};
    checkTriadRow(triads[r], table.source(), r);
  }
  return triads;
}

std::map<int, std::vector<ImuSample>> readImuChain(const CsvTable& table) {
  const std::vector<size_t> c =
      table.columns({"t", "sensor", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"});
  std::map<int, std::vector<ImuSample>> chain;
  for (size_t r = 0; r < table.rows(); ++r) {
    const double id = table.value(r, c[1]);
    if (!std::isfinite(id) || id != std::floor(id))
      throw std::runtime_error(table.source() + ": row " + std::to_string(r + 1) + ": sensor id is not a whole number");
    if (id < 0.0 || id > kMaxSensorId)  // also keeps the cast to int defined
      throw std::runtime_error(table.source() + ": row " + std::to_string(r + 1) + ": sensor id is outside 0.." + std::to_string(kMaxSensorId));
    ImuSample s;
    s.t_s = table.value(r, c[0]);
    s.sensor = static_cast<int>(id);
    s.accel_mps2 = {table.value(r, c[2]), table.value(r, c[3]), table.value(r, c[4])};
    s.gyro_radps = {table.value(r, c[5]), table.value(r, c[6]), table.value(r, c[7])};
    s.mag_uT = {table.value(r, c[8]), table.value(r, c[9]), table.value(r, c[10])};
    checkSampleRow(s, table.source(), r);
    chain[s.sensor].push_back(s);
  }
  return chain;
}

void markClipped(std::map<int, std::vector<ImuSample>>& chain, const RawScale& scale) {
  for (auto& [id, samples] : chain)
    for (ImuSample& s : samples) s.clipped = readsClipped(s, scale);
}

}  // namespace flexnav
