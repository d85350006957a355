// The instrument's tube moved in place: the surface vtkTubeFilter makes of the same centreline
// (points and normals, to float precision), the arc length at every point, and cells that stay
// while the count of centreline points does.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTubeFilter.h>

#include "ui/render/instrument_tube.h"
#include "ui/render/polydata_in_place.h"

namespace flexnav {
namespace {

constexpr double kRadiusMm = 6.5;
constexpr int kSides = 16;

// A 2-turn helix (30 mm radius, 40 mm a turn) after 50 mm straight: bends of every direction.
std::vector<Eigen::Vector3d> helix(int points, double phase = 0.0) {
  std::vector<Eigen::Vector3d> centreline;
  for (int i = 0; i < points; ++i) {
    const double t = 4.0 * M_PI * i / (points - 1);
    centreline.emplace_back(30.0 * std::cos(t + phase), 30.0 * std::sin(t + phase), 50.0 + 40.0 * t / (2.0 * M_PI));
  }
  centreline.insert(centreline.begin(), centreline.front() - Eigen::Vector3d(0, 0, 50));
  return centreline;
}

vtkPolyData* vtkTube(const std::vector<Eigen::Vector3d>& centreline, vtkTubeFilter* tube) {
  vtkNew<vtkPolyData> line;
  placePolyline(line, centreline);
  tube->SetInputData(line);
  tube->SetRadius(kRadiusMm);
  tube->SetNumberOfSides(kSides);
  tube->CappingOn();
  tube->Update();
  return tube->GetOutput();
}

double largestDifference(vtkDataArray* a, vtkDataArray* b) {
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
  return largest;
}

Eigen::Vector3d ringCentre(vtkPolyData* surface, int ring) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int side = 0; side < kSides; ++side) sum += Eigen::Vector3d(surface->GetPoint(ring * kSides + side));
  return sum / kSides;
}

TEST(InstrumentTube, IsTheSurfaceVtkTubeFilterMakes) {
  const std::vector<Eigen::Vector3d> centreline = helix(81);
  InstrumentTube tube(kRadiusMm, kSides);
  tube.place(centreline);
  vtkNew<vtkTubeFilter> filter;
  vtkPolyData* expected = vtkTube(centreline, filter);
  vtkPolyData* surface = tube.surface();
  ASSERT_EQ(surface->GetNumberOfPoints(), expected->GetNumberOfPoints());  // 82 rings and 2 caps of 16
  EXPECT_EQ(surface->GetNumberOfPoints(), (82 + 2) * kSides);
  EXPECT_LT(largestDifference(surface->GetPoints()->GetData(), expected->GetPoints()->GetData()), 1e-4);  // mm
  EXPECT_LT(largestDifference(surface->GetPointData()->GetNormals(), expected->GetPointData()->GetNormals()), 1e-5);
  EXPECT_EQ(surface->GetNumberOfStrips(), kSides + 2);  // the sides and the caps, as vtkTubeFilter's
  EXPECT_EQ(surface->GetNumberOfPolys(), 0);
  EXPECT_EQ(surface->GetStrips()->GetNumberOfConnectivityIds(), expected->GetStrips()->GetNumberOfConnectivityIds());
}

TEST(InstrumentTube, CarriesTheArcLengthAtEveryPoint) {
  const std::vector<Eigen::Vector3d> centreline = {{0, 0, 0}, {0, 0, 10}, {0, 30, 50}};  // 10 + 50 mm
  InstrumentTube tube(kRadiusMm, kSides);
  tube.place(centreline);
  vtkDataArray* arcs = tube.surface()->GetPointData()->GetArray("ArcLength");
  ASSERT_NE(arcs, nullptr);
  EXPECT_DOUBLE_EQ(tube.lengthMm(), 60.0);
  EXPECT_DOUBLE_EQ(arcs->GetTuple1(1 * kSides + 3), 10.0);   // the second ring
  EXPECT_DOUBLE_EQ(arcs->GetTuple1(2 * kSides + 15), 60.0);  // the last ring
  EXPECT_DOUBLE_EQ(arcs->GetTuple1(3 * kSides), 0.0);        // the start cap
  EXPECT_DOUBLE_EQ(arcs->GetTuple1(5 * kSides - 1), 60.0);   // the end cap
}

TEST(InstrumentTube, KeepsItsCellsWhileTheCountOfPointsStays) {
  InstrumentTube tube(kRadiusMm, kSides);
  tube.place(helix(41));
  vtkCellArray* strips = tube.surface()->GetStrips();
  const vtkMTimeType strips_built = strips->GetMTime();
  const Eigen::Vector3d first_ring = ringCentre(tube.surface(), 0);
  tube.place(helix(41, 0.5));  // turned half a radian about the axis: moved 14.7 mm, the same count
  EXPECT_EQ(tube.surface()->GetStrips(), strips);
  EXPECT_EQ(strips->GetMTime(), strips_built);
  EXPECT_NEAR((ringCentre(tube.surface(), 0) - first_ring).norm(), 60.0 * std::sin(0.25), 1e-3);  // mm
  vtkNew<vtkTubeFilter> filter;
  EXPECT_LT(largestDifference(tube.surface()->GetPoints()->GetData(), vtkTube(helix(41, 0.5), filter)->GetPoints()->GetData()), 1e-4);
  tube.place(helix(61));  // another count: new cells
  EXPECT_EQ(tube.surface()->GetNumberOfPoints(), (62 + 2) * kSides);
  EXPECT_EQ(tube.surface()->GetStrips()->GetNumberOfConnectivityIds(), kSides * 2 * 62 + 2 * kSides);
}

TEST(InstrumentTube, ARepeatedPointGetsARingOnItsTwin) {
  std::vector<Eigen::Vector3d> centreline = helix(21);
  centreline.insert(centreline.begin() + 5, centreline[5]);  // a centreline point given twice
  InstrumentTube tube(kRadiusMm, kSides);
  tube.place(centreline);
  vtkPoints* points = tube.surface()->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    const double* p = points->GetPoint(i);
    ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) << "point " << i;
  }
  EXPECT_LT((ringCentre(tube.surface(), 6) - centreline[5]).norm(), 1e-4);
  for (int side = 0; side < kSides; ++side)
    EXPECT_NEAR((Eigen::Vector3d(points->GetPoint(6 * kSides + side)) - centreline[5]).norm(), kRadiusMm, 1e-4);
}

TEST(InstrumentTube, NeedsTwoPoints) {
  InstrumentTube tube(kRadiusMm, kSides);
  EXPECT_THROW(tube.place({{0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace flexnav
