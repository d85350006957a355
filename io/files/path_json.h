#pragma once
// Planned paths (e.g. a colon midline), in mm, read from and written to three kinds of file:
//   - FlexNav's JSON: {"n": N, "points": [[x, y, z], ...]};
//   - 3D Slicer curve markups (.mrk.json): {"markups": [{"type": "Curve", "controlPoints":
//     [{"position": [x, y, z]}, ...]}]}, positions as stored (their coordinateSystem is not applied);
//   - CSV with columns x,y,z (.csv).
#include <string>

#include "core/geometry/polyline.h"

namespace flexnav {

/// Throws std::runtime_error "FILE: what is wrong" (missing points, non-numbers, < 2 points).
Polyline readPathJson(const std::string& path);

/// Any of the three by the file's name (.mrk.json, .csv, else FlexNav's JSON); throws
/// std::runtime_error "FILE: what is wrong".
Polyline readPlannedPath(const std::string& path);

/// Writes `points` (>= 2, finite) atomically as one of the three, by the name as above: a Slicer
/// Curve markup (coordinateSystem LPS, the positions as given, each "defined"), x,y,z CSV or
/// FlexNav's JSON. Throws std::invalid_argument "FILE: reason".
void writePlannedPath(const std::string& path, const Polyline& points);

}  // namespace flexnav
