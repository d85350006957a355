#pragma once
// Shapes over time as CSV (docs/shape.md: `shape`'s columns, then extra ones):
//   centreline: t,arc_mm,x_mm,y_mm,z_mm,tx,ty,tz,nx,ny,nz,sigma_mm  (tangent, normal, 1-sigma)
//   sensors:    t,sensor,arc_mm,x_mm,y_mm,z_mm
// Both written atomically.
#include <string>
#include <vector>

#include "core/common/instrument.h"
#include "core/geometry/centreline.h"
#include "core/shape/shape_pipeline.h"

namespace flexnav {

/// Centrelines over time (t,arc_mm,x_mm,y_mm,z_mm; the simulator's truth_centreline.csv), rows
/// of one time together. Throws std::runtime_error "FILE: reason".
std::vector<TruthCentreline> readCentrelinesCsv(const std::string& path);

std::string shapeCsv(const std::vector<TimedShape>& shapes);
std::string sensorPositionsCsv(const std::vector<TimedShape>& shapes, const InstrumentConfig& instrument);
/// One row per shape: t,trusted,tip_sigma_mm,doubts (core/shape/shape_quality.h; doubts as words).
std::string shapeQualityCsv(const std::vector<TimedShape>& shapes);
void writeShapeCsv(const std::string& path, const std::vector<TimedShape>& shapes);

}  // namespace flexnav
