#include "ui/render/legend_pictures.h"

#include <algorithm>

#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>
#include <vtkUnsignedCharArray.h>

namespace flexnav {

namespace {

// Pixels of the window, their lower left corner and size.
struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;
};

// The rectangle a legend is laid out in (its title and labels too), in the window's pixels, with a
// margin for the rounding of its corners.
PixelBox layoutBox(vtkScalarBarActor* legend, vtkRenderer* renderer) {
  constexpr int kMargin = 2;
  const int* size = renderer->GetRenderWindow()->GetSize();
  const int* from = legend->GetPositionCoordinate()->GetComputedDisplayValue(renderer);
  const int* to = legend->GetPosition2Coordinate()->GetComputedDisplayValue(renderer);
  const auto within = [](int value, int size) { return std::clamp(value, 0, size - 1); };
  const int x0 = within(std::min(from[0], to[0]) - kMargin, size[0]), x1 = within(std::max(from[0], to[0]) + kMargin, size[0]);
  const int y0 = within(std::min(from[1], to[1]) - kMargin, size[1]), y1 = within(std::max(from[1], to[1]) + kMargin, size[1]);
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// The pixels of `box`, read back from the window's last frame (RGBA).
vtkSmartPointer<vtkImageData> readBack(vtkRenderWindow* window, const PixelBox& box) {
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(box.x, box.y, box.x + box.width - 1, box.y + box.height - 1, 0, pixels);
  auto picture = vtkSmartPointer<vtkImageData>::New();
  picture->SetDimensions(box.width, box.height, 1);
  picture->GetPointData()->SetScalars(pixels);
  return picture;
}

// The rectangle a picture covers in the window, in pixels (as a text's), with its texture's corners.
void placeRectangle(vtkPolyData* rectangle, const PixelBox& box) {
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(box.x, box.y, 0.0);
  corners->InsertNextPoint(box.x + box.width, box.y, 0.0);
  corners->InsertNextPoint(box.x + box.width, box.y + box.height, 0.0);
  corners->InsertNextPoint(box.x, box.y + box.height, 0.0);
  vtkNew<vtkFloatArray> texture_corners;
  texture_corners->SetNumberOfComponents(2);
  const float texture_corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& corner : texture_corner) texture_corners->InsertNextTuple2(corner[0], corner[1]);
  const vtkIdType quad[4] = {0, 1, 2, 3};
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(4, quad);
  rectangle->SetPoints(corners);
  rectangle->SetPolys(cells);
  rectangle->GetPointData()->SetTCoords(texture_corners);
}

// The latest change to what a legend shows.
vtkMTimeType lookTime(vtkScalarBarActor* legend) {
  return std::max({legend->GetMTime(), legend->GetLookupTable()->GetMTime(), legend->GetTitleTextProperty()->GetMTime(),
                   legend->GetLabelTextProperty()->GetMTime()});
}

}  // namespace

struct LegendPictures::Legend {
  vtkSmartPointer<vtkScalarBarActor> bar;
  vtkMTimeType drawn = 0;  // lookTime() when last drawn
  vtkNew<vtkPolyData> rectangle;
  vtkNew<vtkPolyDataMapper2D> mapper;
  vtkNew<vtkTexture> texture;
  vtkNew<vtkTexturedActor2D> picture;
};

LegendPictures::LegendPictures(vtkRenderWindow* window) : window_(window) {
  renderer_->SetBackground(0.0, 0.0, 0.0);
  renderer_->SetBackgroundAlpha(0.0);
  renderer_->DrawOff();
  window_->AddRenderer(renderer_);
}

LegendPictures::~LegendPictures() = default;

void LegendPictures::add(vtkScalarBarActor* legend, vtkRenderer* overlay) {
  auto shown = std::make_unique<Legend>();
  shown->bar = legend;
  shown->mapper->SetInputData(shown->rectangle);
  shown->texture->InterpolateOff();
  shown->texture->RepeatOff();
  shown->texture->EdgeClampOn();
  shown->texture->PremultipliedAlphaOn();
  shown->picture->SetMapper(shown->mapper);
  shown->picture->SetTexture(shown->texture);
  shown->picture->SetVisibility(false);  // until drawn
  overlay->AddViewProp(shown->picture);
  renderer_->AddViewProp(legend);
  legends_.push_back(std::move(shown));
}

// All the legends drawn (each lays itself out in its own rectangle), the changed ones read back.
void LegendPictures::update() {
  const auto changed = [](const std::unique_ptr<Legend>& legend) { return lookTime(legend->bar) != legend->drawn; };
  if (std::none_of(legends_.begin(), legends_.end(), changed)) return;
  drawAlone();
  for (const auto& legend : legends_)
    if (changed(legend)) show(*legend);
}

// A frame of the window with the legends alone: its other renderers held off meanwhile.
void LegendPictures::drawAlone() {
  std::vector<vtkRenderer*> held;
  vtkCollectionSimpleIterator at;
  vtkRendererCollection* renderers = window_->GetRenderers();
  renderers->InitTraversal(at);
  while (vtkRenderer* renderer = renderers->GetNextRenderer(at))
    if (renderer != renderer_ && renderer->GetDraw()) held.push_back(renderer);
  for (vtkRenderer* renderer : held) renderer->DrawOff();
  renderer_->DrawOn();
  window_->Render();
  renderer_->DrawOff();
  for (vtkRenderer* renderer : held) renderer->DrawOn();
}

void LegendPictures::show(Legend& legend) {
  const PixelBox box = layoutBox(legend.bar, renderer_);
  legend.texture->SetInputData(readBack(window_, box));
  placeRectangle(legend.rectangle, box);
  legend.picture->SetVisibility(true);
  legend.drawn = lookTime(legend.bar);
}

}  // namespace flexnav
