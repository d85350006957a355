#include "ui/render/instrument_tube.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyLine.h>

#include "core/geometry/polyline.h"
#include "ui/render/polydata_in_place.h"

namespace flexnav {

namespace {

// The unit direction along the centreline at each point, as vtkTubeFilter bevels it: the mean of
// the directions from the point before and to the point after (the nearest ones elsewhere: a
// repeated point takes its twin's; at a hairpin, where the two cancel, the one from before).
Eigen::Matrix3Xd tangentsOf(const std::vector<Eigen::Vector3d>& centreline) {
  const auto n = static_cast<Eigen::Index>(centreline.size());
  Eigen::Matrix3Xd tangents(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index before = i, after = i;
    while (before > 0 && centreline[before] == centreline[i]) --before;
    while (after + 1 < n && centreline[after] == centreline[i]) ++after;
    const Eigen::Vector3d in = centreline[before] == centreline[i] ? Eigen::Vector3d::Zero() : (centreline[i] - centreline[before]).normalized();
    const Eigen::Vector3d out = centreline[after] == centreline[i] ? Eigen::Vector3d::Zero() : (centreline[after] - centreline[i]).normalized();
    const Eigen::Vector3d mean = in + out;
    tangents.col(i) = mean.norm() > 1e-9 ? mean.normalized() : in.norm() > 0.0 ? in : Eigen::Vector3d::UnitZ();
  }
  return tangents;
}

}  // namespace

InstrumentTube::InstrumentTube(double radius_mm, int sides)
    : radius_mm_(radius_mm),
      sides_(sides),
      cos_(Eigen::ArrayXd::LinSpaced(sides, 0.0, 2.0 * M_PI * (sides - 1) / sides).cos()),
      sin_(Eigen::ArrayXd::LinSpaced(sides, 0.0, 2.0 * M_PI * (sides - 1) / sides).sin()) {
  sliding_normals_->SetNumberOfComponents(3);
  normals_->SetName("TubeNormals");
  normals_->SetNumberOfComponents(3);
  arcs_->SetName("ArcLength");
  vtkNew<vtkPoints> points;  // float, as vtkTubeFilter's from a float centreline
  surface_->SetPoints(points);
  surface_->GetPointData()->SetNormals(normals_);
  surface_->GetPointData()->AddArray(arcs_);
}

InstrumentTube::~InstrumentTube() = default;

void InstrumentTube::place(const std::vector<Eigen::Vector3d>& centreline_mm) {
  if (centreline_mm.size() < 2) throw std::invalid_argument("a centreline needs >= 2 points");
  const int rings = static_cast<int>(centreline_mm.size());
  const bool same_rings = centreline_->GetNumberOfPoints() == rings;
  placePolyline(centreline_, centreline_mm);
  if (!same_rings) connect(rings);
  placeRings(centreline_mm);
  placeArcs(centreline_mm);
  surface_->Modified();
}

// A triangle strip between each pair of neighbouring sides, and a strip zigzagging across each
// end cap on copies of the end rings after the rings (the start cap wound facing back, the end cap
// forward): vtkTubeFilter's cells, so the same triangles.
void InstrumentTube::connect(int rings) {
  const vtkIdType points = static_cast<vtkIdType>(rings + 2) * sides_;
  surface_->GetPoints()->SetNumberOfPoints(points);
  normals_->SetNumberOfTuples(points);
  arcs_->SetNumberOfTuples(points);
  vtkNew<vtkCellArray> strips;
  std::vector<vtkIdType> strip(2 * static_cast<size_t>(rings));
  for (int side = 0; side < sides_; ++side) {
    for (int ring = 0; ring < rings; ++ring) {
      strip[2 * ring] = static_cast<vtkIdType>(ring) * sides_ + (side + 1) % sides_;
      strip[2 * ring + 1] = static_cast<vtkIdType>(ring) * sides_ + side;
    }
    strips->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
  }
  std::vector<vtkIdType> start(sides_), end(sides_);
  for (int k = 0; k < sides_; ++k) {  // 0, 1, S-1, 2, S-2, ... and 0, S-1, 1, S-2, ...
    const int across = k % 2 ? (k + 1) / 2 : (sides_ - k / 2) % sides_;
    start[k] = static_cast<vtkIdType>(rings) * sides_ + across;
    end[k] = static_cast<vtkIdType>(rings + 1) * sides_ + (sides_ - across) % sides_;
  }
  strips->InsertNextCell(sides_, start.data());
  strips->InsertNextCell(sides_, end.data());
  surface_->SetStrips(strips);
}

// Ring j around centreline point j: p + r (w cos(k theta) + n' sin(k theta)), with w across the
// tangent and the sliding normal and n' across w and the tangent (vtkTubeFilter's frame).
void InstrumentTube::placeRings(const std::vector<Eigen::Vector3d>& centreline_mm) {
  const auto rings = static_cast<Eigen::Index>(centreline_mm.size());
  sliding_normals_->SetNumberOfTuples(rings);
  vtkPolyLine::GenerateSlidingNormals(centreline_->GetPoints(), centreline_->GetLines(), sliding_normals_);
  const Eigen::Matrix3Xd tangents = tangentsOf(centreline_mm);
  auto* points = static_cast<float*>(surface_->GetPoints()->GetVoidPointer(0));
  Eigen::Map<Eigen::Matrix3Xf> at(points, 3, (rings + 2) * sides_);
  Eigen::Map<Eigen::Matrix3Xf> facing(normals_->GetPointer(0), 3, (rings + 2) * sides_);
  for (Eigen::Index j = 0; j < rings; ++j) {
    const Eigen::Vector3d s = tangents.col(j), n(sliding_normals_->GetTuple3(j));
    const Eigen::Vector3d w = s.cross(n).normalized(), n_prime = w.cross(s).normalized();
    const Eigen::Matrix3Xd around = w * cos_.matrix().transpose() + n_prime * sin_.matrix().transpose();
    facing.middleCols(j * sides_, sides_) = around.cast<float>();
    at.middleCols(j * sides_, sides_) = ((radius_mm_ * around).colwise() + centreline_mm[j]).cast<float>();
  }
  const Eigen::Index start = rings * sides_, end = (rings + 1) * sides_, last_ring = (rings - 1) * sides_;
  at.middleCols(start, sides_) = at.middleCols(0, sides_);
  at.middleCols(end, sides_) = at.middleCols(last_ring, sides_);
  facing.middleCols(start, sides_).colwise() = (-tangents.col(0)).cast<float>();
  facing.middleCols(end, sides_).colwise() = tangents.col(rings - 1).cast<float>();
  surface_->GetPoints()->Modified();
  normals_->Modified();
}

void InstrumentTube::placeArcs(const std::vector<Eigen::Vector3d>& centreline_mm) {
  const std::vector<double> arcs = cumulativeArcLength(centreline_mm);
  const auto rings = static_cast<Eigen::Index>(arcs.size());
  Eigen::Map<Eigen::ArrayXd> at(arcs_->GetPointer(0), (rings + 2) * sides_);
  for (Eigen::Index j = 0; j < rings; ++j) at.segment(j * sides_, sides_).setConstant(arcs[j]);
  at.segment(rings * sides_, sides_).setConstant(arcs.front());
  at.segment((rings + 1) * sides_, sides_).setConstant(arcs.back());
  length_mm_ = arcs.back();
  arcs_->Modified();
}

}  // namespace flexnav
