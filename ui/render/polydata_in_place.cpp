#include "ui/render/polydata_in_place.h"

#include <numeric>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace flexnav {

void placePoints(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& points_mm) {
  if (!poly->GetPoints()) {
    vtkNew<vtkPoints> points;
    poly->SetPoints(points);
  }
  vtkPoints* points = poly->GetPoints();
  points->SetNumberOfPoints(static_cast<vtkIdType>(points_mm.size()));
  for (size_t i = 0; i < points_mm.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), points_mm[i].data());
  points->Modified();
  poly->Modified();
}

void placePolyline(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& points_mm) {
  const auto count = static_cast<vtkIdType>(points_mm.size());
  const bool same_count = poly->GetPoints() && poly->GetPoints()->GetNumberOfPoints() == count && poly->GetNumberOfLines() == 1;
  placePoints(poly, points_mm);
  if (same_count) return;
  std::vector<vtkIdType> ids(points_mm.size());
  std::iota(ids.begin(), ids.end(), vtkIdType{0});
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(count, ids.data());
  poly->SetLines(line);
}

}  // namespace flexnav
