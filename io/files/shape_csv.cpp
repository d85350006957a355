#include "io/files/shape_csv.h"

#include <cmath>
#include <stdexcept>

#include "io/files/atomic_file.h"
#include "io/files/csv_rows.h"
#include "io/files/csv_table.h"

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
  } catch (const std::runtime_error&) {
    throw;  // the table's own errors name the file already
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::string shapeCsv(const std::vector<TimedShape>& shapes) {
  CsvRows rows("t,arc_mm,x_mm,y_mm,z_mm,tx,ty,tz,nx,ny,nz,sigma_mm");
  for (const TimedShape& shape : shapes)
    for (const CentrelineSample& p : shape.shape.centreline) {
      const Eigen::Vector3d t = p.frame.col(0), n = p.frame.col(1);
      rows.fixed(shape.t_s, 6).fixed(p.arc_mm, 3);
      rows.fixed(p.position_mm.x(), 4).fixed(p.position_mm.y(), 4).fixed(p.position_mm.z(), 4);
      rows.fixed(t.x(), 6).fixed(t.y(), 6).fixed(t.z(), 6).fixed(n.x(), 6).fixed(n.y(), 6).fixed(n.z(), 6);
      rows.fixed(p.uncertainty_mm, 3).endRow();
    }
  return rows.str();
}

std::string shapeQualityCsv(const std::vector<TimedShape>& shapes) {
  CsvRows rows("t,trusted,tip_sigma_mm,doubts");
  for (const TimedShape& shape : shapes) {
    rows.fixed(shape.t_s, 6).integer(shape.quality.trusted ? 1 : 0).fixed(shape.quality.tip_error_mm, 3);
    rows.text(describeDoubts(shape.quality.doubts, "; ")).endRow();
  }
  return rows.str();
}

void writeShapeCsv(const std::string& path, const std::vector<TimedShape>& shapes) {
  writeFileAtomically(path, shapeCsv(shapes));
}

std::string sensorPositionsCsv(const std::vector<TimedShape>& shapes, const InstrumentConfig& instrument) {
  CsvRows rows("t,sensor,arc_mm,x_mm,y_mm,z_mm");
  for (const TimedShape& shape : shapes)
    for (size_t i = 0; i < shape.shape.sensor_positions_mm.size(); ++i) {
      const Eigen::Vector3d& p = shape.shape.sensor_positions_mm[i];
      rows.fixed(shape.t_s, 6).integer(instrument.sensors[i].id).fixed(instrument.sensors[i].arc_mm, 3);
      rows.fixed(p.x(), 4).fixed(p.y(), 4).fixed(p.z(), 4).endRow();
    }
  return rows.str();
}

}  // namespace flexnav
