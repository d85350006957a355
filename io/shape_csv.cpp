#include "io/shape_csv.h"

#include <cmath>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/csv_table.h"
#include "io/text_format.h"

namespace flexnav {

std::vector<TruthCentreline> readCentrelinesCsv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  try {
    const std::vector<size_t> c = table.columns({"t", "arc_mm", "x_mm", "y_mm", "z_mm"});
    std::vector<TruthCentreline> lines;
    for (size_t r = 0; r < table.rows(); ++r) {
      const std::string row = "row " + std::to_string(r + 1) + ": ";
      const double t = table.value(r, c[0]), arc = table.value(r, c[1]);
      const Eigen::Vector3d p(table.value(r, c[2]), table.value(r, c[3]), table.value(r, c[4]));
      if (!std::isfinite(t) || !std::isfinite(arc) || !p.allFinite()) throw std::invalid_argument(row + "a value is not finite");
      if (!lines.empty() && t < lines.back().t_s - 1e-9) throw std::invalid_argument(row + "times must not decrease");
      if (lines.empty() || t > lines.back().t_s + 1e-9) lines.push_back({t, {}});
      if (!lines.back().points.empty() && !(arc > lines.back().points.back().arc_mm))
        throw std::invalid_argument(row + "arcs must increase within one time");
      lines.back().points.push_back({arc, p});
    }
    if (lines.empty()) throw std::invalid_argument("no centreline rows");
    return lines;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void writeShapeCsv(const std::string& path, const std::vector<TimedShape>& shapes) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,arc_mm,x_mm,y_mm,z_mm,tx,ty,tz,nx,ny,nz,sigma_mm\n";
  for (const TimedShape& shape : shapes)
    for (const CentrelineSample& p : shape.shape.centreline) {
      const Eigen::Vector3d t = p.frame.col(0), n = p.frame.col(1);
      out << formatted("%.6f,%.3f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f\n", shape.t_s, p.arc_mm,
                       p.position_mm.x(), p.position_mm.y(), p.position_mm.z(), t.x(), t.y(), t.z(), n.x(), n.y(),
                       n.z(), p.uncertainty_mm);
    }
  file.commit();
}

void writeSensorPositionsCsv(const std::string& path, const std::vector<TimedShape>& shapes,
                             const InstrumentConfig& instrument) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,sensor,arc_mm,x_mm,y_mm,z_mm\n";
  for (const TimedShape& shape : shapes)
    for (size_t i = 0; i < shape.shape.sensor_positions_mm.size(); ++i) {
      const Eigen::Vector3d& p = shape.shape.sensor_positions_mm[i];
      out << formatted("%.6f,%d,%.3f,%.4f,%.4f,%.4f\n", shape.t_s, instrument.sensors[i].id,
                       instrument.sensors[i].arc_mm, p.x(), p.y(), p.z());
    }
  file.commit();
}

}  // namespace flexnav
