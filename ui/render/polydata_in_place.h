#pragma once
// Points and polylines that move from frame to frame, updated in place: the same vtkPoints,
// modified, and cells rebuilt only when the count of points changes, so that a mapper re-sends
// the moved points and keeps its index buffer (and no pipeline objects are made and collected).
#include <vector>

#include <Eigen/Core>

class vtkPolyData;

namespace flexnav {

/// `poly` becomes `points_mm` as one polyline (cell 0 .. n-1).
void placePolyline(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& points_mm);
/// `poly` becomes `points_mm`, points alone (no cells): a glyph filter's input.
void placePoints(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& points_mm);

}  // namespace flexnav
