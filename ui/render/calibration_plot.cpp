#include "ui/render/calibration_plot.h"

#include <stdexcept>

#include <Eigen/Dense>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkVertexGlyphFilter.h>
#include <vtkLookupTable.h>

#include "io/files/text_format.h"
#include "ui/render/window_capture.h"

namespace flexnav {

namespace {

constexpr double kBackground[3] = {1.0, 1.0, 1.0};

vtkNew<vtkPolyData> pointCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& scalars) {
  vtkNew<vtkPoints> vtk_points;
  vtkNew<vtkDoubleArray> values;
  values->SetName("NormError");
  for (size_t i = 0; i < points.size(); ++i) {
    vtk_points->InsertNextPoint(points[i].data());
    values->InsertNextValue(scalars[i]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(vtk_points);
  poly->GetPointData()->SetScalars(values);
  vtkNew<vtkVertexGlyphFilter> vertices;
  vertices->SetInputData(poly);
  vertices->Update();
  vtkNew<vtkPolyData> out;
  out->ShallowCopy(vertices->GetOutput());
  return out;
}

vtkNew<vtkActor> cloudActor(vtkPolyData* cloud, vtkLookupTable* lut, double range) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(-range, range);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(3);
  return actor;
}

// A sphere of `radius` at the origin, mapped by `transform`: dots (reference) or a veil (fit).
vtkNew<vtkActor> sphereActor(double radius, vtkTransform* transform, bool dots) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(dots ? 36 : 48);
  sphere->SetPhiResolution(dots ? 18 : 24);
  vtkNew<vtkTransformPolyDataFilter> mapped;
  mapped->SetInputConnection(sphere->GetOutputPort());
  mapped->SetTransform(transform);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(mapped->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (dots) {
    actor->GetProperty()->SetRepresentationToPoints();
    actor->GetProperty()->SetPointSize(2);
    actor->GetProperty()->SetColor(0.35, 0.35, 0.35);
  } else {
    actor->GetProperty()->SetColor(0.55, 0.75, 0.95);
    actor->GetProperty()->SetOpacity(0.25);
  }
  return actor;
}

vtkNew<vtkTextActor> label(const std::string& text) {
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  actor->GetTextProperty()->SetFontSize(18);
  actor->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  actor->SetDisplayPosition(12, 12);
  return actor;
}

void lookFromOblique(vtkRenderer* renderer) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(1.0, -1.6, 0.9);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
}

}  // namespace

std::string calibrationPlotPng(const std::vector<Eigen::Vector3d>& raw, const EllipsoidCalibration& c,
                               const std::string& title) {
  std::vector<Eigen::Vector3d> calibrated;
  std::vector<double> error;
  double worst = 0.0;
  for (const auto& r : raw) {
    calibrated.push_back(c.apply(r));
    error.push_back(calibrated.back().norm() / c.reference_norm - 1.0);
    worst = std::max(worst, std::abs(error.back()));
  }
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->Build();
  const double range = std::max(1e-4, std::min(worst, 0.05));

  // Left: raw units. The fitted ellipsoid is the reference sphere mapped by matrix^-1, + offset.
  const Eigen::Matrix3d inverse = c.matrix.inverse();
  vtkNew<vtkMatrix4x4> to_raw;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) to_raw->SetElement(r, k, inverse(r, k));
    to_raw->SetElement(r, 3, c.offset[r]);
  }
  vtkNew<vtkTransform> ellipsoid_transform;
  ellipsoid_transform->SetMatrix(to_raw);
  vtkNew<vtkTransform> identity;
  const double raw_radius = std::cbrt(std::abs(inverse.determinant())) * c.reference_norm;

  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  left->AddActor(cloudActor(pointCloud(raw, error), lut, range));
  left->AddActor(sphereActor(c.reference_norm, ellipsoid_transform, false));
  left->AddActor(sphereActor(raw_radius, identity, true));
  left->AddViewProp(label("raw samples on the fitted ellipsoid; dots: reference sphere"));
  right->AddActor(cloudActor(pointCloud(calibrated, error), lut, range));
  right->AddActor(sphereActor(c.reference_norm, identity, true));
  right->AddViewProp(label(formatted("calibrated (%s model): norm error colour", toString(c.model).c_str())));
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("|x|/ref - 1");
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.12);
  bar->SetHeight(0.45);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  right->AddViewProp(bar);
  vtkNew<vtkTextActor> heading;
  heading->SetInput(title.c_str());
  heading->GetTextProperty()->SetFontSize(16);
  heading->GetTextProperty()->SetColor(0.3, 0.3, 0.3);
  heading->SetDisplayPosition(12, 570);
  left->AddViewProp(heading);
  for (vtkRenderer* r : {left.Get(), right.Get()}) {
    r->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    lookFromOblique(r);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1400, 600);
  window->AddRenderer(left);
  window->AddRenderer(right);
  window->Render();
  WindowPng png = windowPng(window, kBackground);
  if (png.lit < 1000) throw std::runtime_error("the rendered calibration plot is blank");
  return std::move(png.bytes);
}

}  // namespace flexnav
