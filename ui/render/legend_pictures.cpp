#include "ui/render/legend_pictures.h"

#include <algorithm>
#include <cstring>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>
#include <vtkWindowToImageFilter.h>

namespace flexnav {

namespace {

// Pixels of a picture, its lower left corner and size (0 by 0: none).
struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;
};

// The pixels that an RGBA picture covers (alpha above 0).
PixelBox coveredBox(vtkImageData* rgba) {
  int size[3];
  rgba->GetDimensions(size);
  const auto* pixels = static_cast<const unsigned char*>(rgba->GetScalarPointer());
  int x0 = size[0], y0 = size[1], x1 = -1, y1 = -1;
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x)
      if (pixels[4 * (static_cast<size_t>(y) * size[0] + x) + 3] > 0) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

vtkSmartPointer<vtkImageData> cropped(vtkImageData* rgba, const PixelBox& box) {
  int size[3];
  rgba->GetDimensions(size);
  auto crop = vtkSmartPointer<vtkImageData>::New();
  crop->SetDimensions(box.width, box.height, 1);
  crop->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  const auto* from = static_cast<const unsigned char*>(rgba->GetScalarPointer());
  auto* to = static_cast<unsigned char*>(crop->GetScalarPointer());
  const size_t row = 4 * static_cast<size_t>(box.width);
  for (int y = 0; y < box.height; ++y)
    std::memcpy(to + y * row, from + 4 * ((static_cast<size_t>(box.y) + y) * size[0] + box.x), row);
  return crop;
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

LegendPictures::LegendPictures(int width, int height) {
  renderer_->SetBackground(0.0, 0.0, 0.0);
  renderer_->SetBackgroundAlpha(0.0);
  window_->SetOffScreenRendering(1);
  window_->SetAlphaBitPlanes(1);
  window_->SetMultiSamples(0);
  window_->SetSize(width, height);
  window_->AddRenderer(renderer_);
  grab_->SetInput(window_);
  grab_->SetInputBufferTypeToRGBA();
  grab_->ReadFrontBufferOff();
  grab_->ShouldRerenderOff();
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
  legends_.push_back(std::move(shown));
}

void LegendPictures::update() {
  for (const auto& legend : legends_)
    if (lookTime(legend->bar) != legend->drawn) draw(*legend);
}

// The legend alone in the transparent window, read back and cut to what it covers.
void LegendPictures::draw(Legend& legend) {
  renderer_->AddViewProp(legend.bar);
  window_->Render();
  grab_->Modified();
  grab_->Update();
  renderer_->RemoveViewProp(legend.bar);
  legend.drawn = lookTime(legend.bar);
  const PixelBox box = coveredBox(grab_->GetOutput());
  legend.picture->SetVisibility(box.width > 0);
  if (box.width == 0) return;
  legend.texture->SetInputData(cropped(grab_->GetOutput(), box));
  placeRectangle(legend.rectangle, box);
}

}  // namespace flexnav
