// The scene's legends as pictures: over a picture of many colours they look as the legends drawn
// over it directly (each channel within a unit of 255: rounding), and a legend is drawn anew when
// its table's range changes; at the sizes the program renders. Needs a display: ctest runs it under
// xvfb-run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include "ui/render/legend_pictures.h"

namespace flexnav {
namespace {

vtkSmartPointer<vtkScalarBarActor> legend(vtkLookupTable* colours, double x, double y) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(colours);
  bar->SetTitle("arc (mm)");
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.0f");
  bar->SetWidth(0.08);
  bar->SetHeight(0.4);
  bar->SetPosition(x, y);
  return bar;
}

// A window whose background runs from red to blue (what the legends are blended over), read back as RGB.
struct Window {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  int width, height;
  Window(int width, int height) : width(width), height(height) {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.9, 0.2, 0.1);
    renderer->SetBackground2(0.1, 0.3, 0.9);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(width, height);
    window->AddRenderer(renderer);
  }
  std::vector<int> picture() {
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    const auto* rgb = static_cast<const unsigned char*>(grab->GetOutput()->GetScalarPointer());
    return std::vector<int>(rgb, rgb + 3 * width * height);
  }
};

int largestDifference(const std::vector<int>& a, const std::vector<int>& b) {
  int largest = 0;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
  return largest;
}

long differingBy(const std::vector<int>& a, const std::vector<int>& b, int more_than) {
  long count = 0;
  for (size_t i = 0; i < a.size(); ++i) count += std::abs(a[i] - b[i]) > more_than;
  return count;
}

// The legends drawn directly, in a window of their own (their drawing belongs to one window).
std::vector<int> drawnDirectly(double top_mm, int width, int height) {
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.66, 0.0);
  colours->SetRange(0.0, top_mm);
  colours->Build();
  Window direct(width, height);
  direct.renderer->AddViewProp(legend(colours, 0.82, 0.1));
  direct.renderer->AddViewProp(legend(colours, 0.02, 0.55));
  return direct.picture();
}

class LegendPicturesAtSize : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(LegendPicturesAtSize, LookAsTheLegendsDrawnDirectlyAndAreDrawnAnewWhenTheRangeChanges) {
  const auto [width, height] = GetParam();
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.66, 0.0);
  colours->SetRange(0.0, 1600.0);
  colours->Build();
  Window scene(width, height);
  const std::vector<int> bare = scene.picture();
  LegendPictures pictures(scene.window);
  pictures.add(legend(colours, 0.82, 0.1), scene.renderer);
  pictures.add(legend(colours, 0.02, 0.55), scene.renderer);
  pictures.update();
  const std::vector<int> shown = scene.picture(), direct = drawnDirectly(1600.0, width, height);
  EXPECT_GT(differingBy(bare, direct, 40), width * height / 100);  // the legends are seen
  EXPECT_LE(largestDifference(shown, direct), 1);

  colours->SetRange(0.0, 800.0);
  pictures.update();
  const std::vector<int> shown_again = scene.picture(), direct_again = drawnDirectly(800.0, width, height);
  EXPECT_GT(differingBy(shown, shown_again, 40), 20);  // the labels read otherwise
  EXPECT_LE(largestDifference(shown_again, direct_again), 1);
}

// `flexnav render`'s default and the sizes its tests use; the demo's.
INSTANTIATE_TEST_SUITE_P(RenderSizes, LegendPicturesAtSize,
                         ::testing::Values(std::pair{1280, 720}, std::pair{640, 360}, std::pair{320, 240}, std::pair{321, 241},
                                           std::pair{640, 480}, std::pair{1280, 960}));

}  // namespace
}  // namespace flexnav
