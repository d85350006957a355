#pragma once
// How far a reconstructed shape is from the true centreline: distances between points at the
// same arc (stricter than distance to the curve: sliding along the shaft counts too).
#include <vector>

#include "core/geometry/centreline.h"
#include "core/shape/shape_pipeline.h"

namespace flexnav {

struct ShapeError {
  double rms_mm = 0.0;       // over every compared time and arc
  double max_mm = 0.0;
  double tip_rms_mm = 0.0;   // at the distal end, over the compared times
  double tip_max_mm = 0.0;
  double tangent_rms_deg = 0.0;  // the shape's direction against the truth's, at the same points
  double tangent_max_deg = 0.0;
  int frames = 0;            // times present in both
  int points = 0;
};

/// The truth at time t (within 1 us; `truth` in time order), or none.
const TruthCentreline* truthAt(const std::vector<TruthCentreline>& truth, double t_s);

/// Compares each shape with the truth at the same time (within 1 us); truth points must be
/// sampled at a step that divides the shape's arcs (the simulator's 1 mm does), else throws
/// std::invalid_argument.
ShapeError compareWithTruth(const std::vector<TimedShape>& shapes, const std::vector<TruthCentreline>& truth);

}  // namespace flexnav
