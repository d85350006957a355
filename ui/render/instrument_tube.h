#pragma once
// The instrument's tube, moved in place from frame to frame: vtkTubeFilter's surface (rings of
// `sides` points around each centreline point on its sliding normals, both ends capped, smooth
// normals) with the centreline's "ArcLength" (mm) at every point, kept in one vtkPolyData whose
// cells stay while the centreline keeps its count of points. A new tube every frame ran a pipeline
// and made, then collected, its objects; here the points, normals and arcs are rewritten in place
// (VTK 9.2's mapper still rebuilds the index buffer whenever it re-sends the points: 5k triangles).
#include <vector>

#include <Eigen/Core>
#include <vtkNew.h>

class vtkDoubleArray;
class vtkFloatArray;
class vtkPolyData;

namespace flexnav {

class InstrumentTube {
 public:
  InstrumentTube(double radius_mm, int sides);
  ~InstrumentTube();

  /// Lays the tube along `centreline_mm` (proximal to distal). Throws std::invalid_argument for
  /// fewer than 2 points.
  void place(const std::vector<Eigen::Vector3d>& centreline_mm);
  vtkPolyData* surface() const { return surface_; }
  /// The centreline's arc length (mm): the top of the tube's colour scale.
  double lengthMm() const { return length_mm_; }

 private:
  void connect(int rings);
  void placeRings(const std::vector<Eigen::Vector3d>& centreline_mm);
  void placeArcs(const std::vector<Eigen::Vector3d>& centreline_mm);

  double radius_mm_;
  int sides_;
  Eigen::ArrayXd cos_, sin_;  // of each side's angle
  vtkNew<vtkPolyData> centreline_;
  vtkNew<vtkFloatArray> sliding_normals_;
  vtkNew<vtkPolyData> surface_;
  vtkNew<vtkFloatArray> normals_;
  vtkNew<vtkDoubleArray> arcs_;
  double length_mm_ = 0.0;
};

}  // namespace flexnav
