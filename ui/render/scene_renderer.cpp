#include "ui/render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "FlexNavMeshPolyData.h"
#include "core/geometry/polyline.h"
#include "io/files/text_format.h"
#include "io/files/triangle_mesh.h"
#include "ui/render/instrument_tube.h"
#include "ui/render/legend_pictures.h"
#include "ui/render/picture_writer.h"
#include "ui/render/polydata_in_place.h"

namespace flexnav {

namespace {

constexpr double kBackground[3] = {0.09, 0.10, 0.13};
constexpr double kCaptionColour[3] = {0.95, 0.95, 0.95};
constexpr double kWarningColour[3] = {1.0, 0.7, 0.1};  // amber: a shape not to be trusted
constexpr int kTubeSides = 16;

struct MeshLook {
  double colour[3];
  double opacity;
};
constexpr MeshLook kOrgan{{0.93, 0.62, 0.55}, 0.22};
constexpr MeshLook kBody{{0.75, 0.78, 0.85}, 0.07};  // seen through, so the organs stay in view

vtkSmartPointer<vtkPolyData> meshOf(const std::string& path) {
  const TriangleMesh mesh = readTriangleMesh(path);  // a bad file: one line, not VTK's error log
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": no triangles to render");
  return MeshPolyData(mesh);
}

vtkNew<vtkActor> meshActor(vtkPolyData* mesh, const MeshLook& look) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(look.colour[0], look.colour[1], look.colour[2]);
  actor->GetProperty()->SetOpacity(look.opacity);
  return actor;
}

// Look across the organ's thinnest extent: for a colon that is the coronal view.
void aimCamera(vtkRenderer* renderer, const double bounds[6]) {
  int thinnest = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (bounds[2 * axis + 1] - bounds[2 * axis] < bounds[2 * thinnest + 1] - bounds[2 * thinnest]) thinnest = axis;
  double centre[3], position[3], up[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) centre[i] = position[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  position[thinnest] -= 1000.0;
  up[thinnest == 2 ? 1 : 2] = 1.0;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(up);
  renderer->ResetCamera(bounds);
  camera->Zoom(1.25);
}

// The endoscope's view: from the tip along its last segment, the world's z (or y) kept up.
void aimFromTip(vtkCamera* camera, const std::vector<Eigen::Vector3d>& centreline) {
  const Eigen::Vector3d tip = centreline.back();
  const Eigen::Vector3d along = (tip - centreline[centreline.size() - 2]).normalized();
  const Eigen::Vector3d up = std::abs(along.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d focal = tip + 50.0 * along;
  camera->SetPosition(tip.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->SetViewAngle(70.0);
  camera->SetClippingRange(1.0, 2000.0);
}

// The fixed view's direction and distance, centred on the tip.
void follow(vtkCamera* camera, const Eigen::Vector3d& tip) {
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->SetFocalPoint(tip.data());
  camera->SetPosition(tip.x() + position[0] - focal[0], tip.y() + position[1] - focal[1], tip.z() + position[2] - focal[2]);
}

// The plan coloured by the distance still to go along it, grey behind the tip.
vtkNew<vtkLookupTable> toGoColours() {
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.33, 0.72);  // green close ahead, through cyan to blue far
  lut->SetValueRange(1.0, 0.9);
  lut->SetBelowRangeColor(0.45, 0.45, 0.45, 1.0);
  lut->UseBelowRangeColorOn();
  lut->Build();
  return lut;
}

constexpr int kLegendLabels = 5;
constexpr const char* kLegendLabel = "%.0f";  // 0 .. 1600 mm, not 0.0e+00 .. 1.6e+03

vtkNew<vtkScalarBarActor> legend(vtkLookupTable* lut, const char* title, double x, double y) {
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(kLegendLabels);
  bar->SetLabelFormat(kLegendLabel);
  bar->SetWidth(0.08);
  bar->SetHeight(0.4);
  bar->SetPosition(x, y);
  return bar;
}

// Whether a legend from 0 to `top` reads as one from 0 to `other_top` does: the same labels, evenly
// spaced as vtkScalarBarActor places them.
bool legendReadsSame(double top, double other_top) {
  for (int i = 1; i < kLegendLabels; ++i) {
    const double share = static_cast<double>(i) / (kLegendLabels - 1);
    if (formatted(kLegendLabel, top * share) != formatted(kLegendLabel, other_top * share)) return false;
  }
  return true;
}

}  // namespace

struct SceneRenderer::Pipeline {
  explicit Pipeline(double tube_radius_mm) : legends(window), tube(tube_radius_mm, kTubeSides) {}
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;     // the 3D layer
  vtkNew<vtkRenderer> annotations;  // the 2D layer over it: legends and caption
  LegendPictures legends;           // drawn in the window, shown in the 2D layer
  InstrumentTube tube;
  vtkNew<vtkPolyDataMapper> tube_mapper;
  vtkNew<vtkLookupTable> arc_colours;
  double shown_length_mm = NAN;  // the top of the tube's colour scale and legend
  vtkNew<vtkPolyData> sensors;
  vtkNew<vtkTextActor> caption;
  vtkNew<vtkPolyData> reference_line;
  vtkNew<vtkPolyDataMapper> reference_mapper;
  vtkNew<vtkActor> reference;
  std::vector<vtkSmartPointer<vtkPolyData>> organs;
  vtkNew<vtkPolyData> plan;
  vtkNew<vtkDoubleArray> plan_to_go;  // per plan point: its arc less the tip's (mm)
  std::vector<double> plan_arcs_mm;
  double shown_tip_plan_arc_mm = NAN;
  vtkNew<vtkPolyDataMapper> plan_mapper;
  CameraMode camera = CameraMode::kFixed;
  vtkNew<vtkWindowToImageFilter> grab;
  PictureWriter pictures{kBackground};
  bool aimed = false;  // the fixed view is set from the meshes, or else from the first frame
  RendererTimer scene_timer{renderer}, annotations_timer{annotations};  // after the renderers: removed first
  FrameTimes times;
};

SceneRenderer::SceneRenderer(const SceneSettings& settings) : pipeline_(std::make_unique<Pipeline>(settings.tube_radius_mm)) {
  Pipeline& p = *pipeline_;
  p.camera = settings.camera;
  for (const std::string& mesh : settings.body_meshes) p.renderer->AddActor(meshActor(meshOf(mesh), kBody));
  for (const std::string& mesh : settings.meshes) {
    p.organs.push_back(meshOf(mesh));
    p.renderer->AddActor(meshActor(p.organs.back(), kOrgan));
  }
  if (settings.plan_mm.size() >= 2) addPlan(settings.plan_mm);
  if (!settings.meshes.empty() || !settings.body_meshes.empty()) {  // before the instrument's actors, which have no data yet
    aimCamera(p.renderer, p.renderer->ComputeVisiblePropBounds());
    p.aimed = true;
  }
  addInstrument(settings.tube_radius_mm);
  p.caption->GetTextProperty()->SetFontSize(std::max(12, settings.width / 58));
  p.caption->GetTextProperty()->SetColor(kCaptionColour);
  p.caption->SetDisplayPosition(16, 16);
  p.legends.add(legend(p.arc_colours, "arc (mm)", 0.82, 0.1), p.annotations);
  p.annotations->AddViewProp(p.caption);
  setUpWindow(settings.width, settings.height);
}

SceneRenderer::~SceneRenderer() = default;

// The tube coloured by arc length, white beads at the sensors, the truth as a thin white line.
void SceneRenderer::addInstrument(double tube_radius_mm) {
  Pipeline& p = *pipeline_;
  p.tube_mapper->SetInputData(p.tube.surface());
  p.arc_colours->SetHueRange(0.66, 0.0);
  p.arc_colours->Build();
  p.tube_mapper->SetLookupTable(p.arc_colours);
  p.tube_mapper->SetScalarModeToUsePointFieldData();
  p.tube_mapper->SelectColorArray("ArcLength");
  vtkNew<vtkActor> tube_actor;
  tube_actor->SetMapper(p.tube_mapper);
  // The tube and the beads are closed and opaque: their far sides are never seen, and a software
  // renderer spends less on what it need not draw.
  tube_actor->GetProperty()->BackfaceCullingOn();

  vtkNew<vtkSphereSource> bead;
  bead->SetRadius(tube_radius_mm * 1.35);
  bead->SetThetaResolution(16);
  bead->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> bead_mapper;  // one sphere drawn at each sensor: no new geometry each frame
  bead_mapper->SetSourceConnection(bead->GetOutputPort());
  bead_mapper->SetInputData(p.sensors);
  bead_mapper->ScalingOff();
  bead_mapper->OrientOff();
  bead_mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> bead_actor;
  bead_actor->SetMapper(bead_mapper);
  bead_actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  bead_actor->GetProperty()->BackfaceCullingOn();

  p.renderer->AddActor(tube_actor);
  p.renderer->AddActor(bead_actor);
  p.reference_mapper->SetInputData(p.reference_line);
  p.reference->SetMapper(p.reference_mapper);
  p.reference->GetProperty()->SetColor(1.0, 1.0, 1.0);
  p.reference->GetProperty()->SetLineWidth(2.0);
  p.reference->SetVisibility(false);
  p.renderer->AddActor(p.reference);
}

void SceneRenderer::setUpWindow(int width, int height) {
  Pipeline& p = *pipeline_;
  p.renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  // No depth peeling, nor VTK's order-independent blending (its default without peeling: two float
  // buffers cleared, drawn into and composited each frame), but plain alpha blending in drawing
  // order: each mesh is one colour and opacity, and blending layers of one colour hardly depends on
  // their order, so the picture is the same to the eye (against 50 peels: 0.5 of 255 mean difference
  // from outside the colon, 1.6 from the tip; the order-independent blending's 0.3 and 1.8) at a
  // quarter less of the frame's time on a software renderer. vtkRenderStepsPass is VTK's standard
  // sequence of render steps, its translucent step the plain one.
  p.renderer->SetUseDepthPeeling(0);
  vtkNew<vtkRenderStepsPass> steps;
  p.renderer->SetPass(steps);
  p.annotations->SetLayer(1);  // drawn over the scene, without clearing it
  p.window->SetNumberOfLayers(2);
  p.window->SetOffScreenRendering(1);
  p.window->SetAlphaBitPlanes(1);
  p.window->SetMultiSamples(0);
  p.window->SetSize(width, height);
  p.grab->SetInput(p.window);
  p.grab->ReadFrontBufferOff();
  p.grab->ShouldRerenderOff();  // draw() has just rendered: reading is enough
  p.window->AddRenderer(p.renderer);
  p.window->AddRenderer(p.annotations);
}

void SceneRenderer::addPlan(const std::vector<Eigen::Vector3d>& plan_mm) {
  Pipeline& p = *pipeline_;
  placePolyline(p.plan, plan_mm);
  p.plan_arcs_mm = cumulativeArcLength(plan_mm);
  p.plan_to_go->SetName("ToGo");
  p.plan_to_go->SetNumberOfValues(static_cast<vtkIdType>(plan_mm.size()));
  p.plan_to_go->Fill(-1.0);  // no tip yet: all grey
  p.plan->GetPointData()->SetScalars(p.plan_to_go);
  vtkNew<vtkLookupTable> lut = toGoColours();
  lut->SetRange(0.0, p.plan_arcs_mm.back());  // here, not by the mapper: the legend is right while the plan is out of view
  p.plan_mapper->SetInputData(p.plan);
  p.plan_mapper->SetLookupTable(lut);
  p.plan_mapper->SetScalarRange(0.0, p.plan_arcs_mm.back());
  vtkNew<vtkActor> plan;
  plan->SetMapper(p.plan_mapper);
  plan->GetProperty()->SetLineWidth(3.0);
  p.renderer->AddActor(plan);
  p.legends.add(legend(lut, "to go (mm)", 0.02, 0.55), p.annotations);  // above the caption
}

void SceneRenderer::showPlanAhead(double tip_plan_arc_mm) {
  Pipeline& p = *pipeline_;
  const bool same = tip_plan_arc_mm == p.shown_tip_plan_arc_mm || (std::isnan(tip_plan_arc_mm) && std::isnan(p.shown_tip_plan_arc_mm));
  if (p.plan_arcs_mm.empty() || same) return;
  for (size_t i = 0; i < p.plan_arcs_mm.size(); ++i)
    p.plan_to_go->SetValue(static_cast<vtkIdType>(i), std::isnan(tip_plan_arc_mm) ? -1.0 : p.plan_arcs_mm[i] - tip_plan_arc_mm);
  p.plan_to_go->Modified();
  p.shown_tip_plan_arc_mm = tip_plan_arc_mm;
}

void SceneRenderer::moveOrgan(size_t organ, const std::vector<Eigen::Vector3f>& points_mm) {
  Pipeline& p = *pipeline_;
  if (organ >= p.organs.size()) throw std::invalid_argument(formatted("no organ mesh %zu of %zu", organ, p.organs.size()));
  vtkPoints* points = p.organs[organ]->GetPoints();
  if (static_cast<vtkIdType>(points_mm.size()) != points->GetNumberOfPoints())
    throw std::invalid_argument(formatted("organ mesh %zu has %lld points, not %zu", organ,
                                          static_cast<long long>(points->GetNumberOfPoints()), points_mm.size()));
  for (size_t i = 0; i < points_mm.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), points_mm[i].data());
  points->Modified();
}

// The instrument, the sensors and the truth moved in place (their cells kept).
void SceneRenderer::placeInstrument(const SceneInstant& instant) {
  Pipeline& p = *pipeline_;
  p.tube.place(instant.centreline_mm);
  showArcRange(p.tube.lengthMm());
  placePoints(p.sensors, instant.sensors_mm);
  p.reference->SetVisibility(instant.reference_mm.size() >= 2);
  if (instant.reference_mm.size() >= 2) placePolyline(p.reference_line, instant.reference_mm);
}

// The colour scale follows the instrument's length whenever the legend would read otherwise: the
// length changes by fractions of a mm from frame to frame (less than a tenth of a colour), and a
// range set anew each time re-laid the legend out and rebuilt the tube's shaders every frame. Set on
// the table itself, so that the legend is right while the tube is out of view.
void SceneRenderer::showArcRange(double length_mm) {
  Pipeline& p = *pipeline_;
  if (legendReadsSame(length_mm, p.shown_length_mm)) return;
  p.arc_colours->SetRange(0.0, length_mm);
  p.tube_mapper->SetScalarRange(0.0, length_mm);
  p.shown_length_mm = length_mm;
}

void SceneRenderer::draw(const SceneInstant& instant) {
  Pipeline& p = *pipeline_;
  if (instant.centreline_mm.size() < 2) throw std::invalid_argument("a centreline needs >= 2 points");
  const Stopwatch geometry;
  placeInstrument(instant);
  p.caption->SetInput(instant.caption.c_str());
  p.caption->GetTextProperty()->SetColor(instant.warning ? kWarningColour : kCaptionColour);
  showPlanAhead(instant.tip_plan_arc_mm);
  if (!p.aimed) {
    aimCamera(p.renderer, p.tube.surface()->GetBounds());
    p.aimed = true;
  }
  if (p.camera == CameraMode::kFollow) follow(p.renderer->GetActiveCamera(), instant.centreline_mm.back());
  if (p.camera == CameraMode::kTip) aimFromTip(p.renderer->GetActiveCamera(), instant.centreline_mm);
  p.times = FrameTimes{};
  p.times.geometry_ms = geometry.ms();
  const Stopwatch legends;
  p.legends.update();
  p.times.legends_ms = legends.ms();
  const Stopwatch render;
  p.window->Render();
  p.times.render_ms = render.ms();
  p.times.scene_ms = p.scene_timer.lastMs();
  p.times.annotations_ms = p.annotations_timer.lastMs();
}

void SceneRenderer::render(const SceneInstant& instant, const std::string& png_path) {
  Pipeline& p = *pipeline_;
  draw(instant);
  const Stopwatch capture;
  p.grab->Modified();  // one read of the window for the picture and the video
  p.grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(p.grab->GetOutput());  // the writer's own: the next frame reuses the grab's
  p.times.capture_ms = capture.ms();
  p.pictures.submit(image, png_path);
}

const FrameTimes& SceneRenderer::lastFrameTimes() const { return pipeline_->times; }

void SceneRenderer::startVideo(const std::string& path, double fps) { pipeline_->pictures.startVideo(path, fps); }

void SceneRenderer::finish() { pipeline_->pictures.finish(); }

}  // namespace flexnav
