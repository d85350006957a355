#pragma once
// The scene's legends (colour scales with their titles and labels) drawn in an off-screen window of
// the scene window's size, each read back from the rectangle it lays itself out in as a picture and
// shown as one textured rectangle; drawn and read again only when a legend changes (its table's
// range or colours, its title, its text). On a software renderer a scale drawn directly costs every
// frame the layout checks and drawing of its bar and of six text textures; its picture is one. The
// pictures keep their colours premultiplied by coverage, as blending over a transparent background
// leaves them, and are blended as such: the scene looks as with the legends drawn over it (within
// rounding, a unit of 255).
#include <memory>
#include <vector>

#include <vtkNew.h>

class vtkRenderWindow;
class vtkRenderer;
class vtkScalarBarActor;

namespace flexnav {

class LegendPictures {
 public:
  /// The size of the scene's window, in pixels: the legends are laid out as in it.
  LegendPictures(int width, int height);
  ~LegendPictures();
  LegendPictures(const LegendPictures&) = delete;
  LegendPictures& operator=(const LegendPictures&) = delete;

  /// Shows `legend` as a picture in `overlay` (the scene's 2D layer, of the size given).
  void add(vtkScalarBarActor* legend, vtkRenderer* overlay);
  /// Draws anew the pictures of the legends changed since they were drawn. Needs a display.
  void update();

 private:
  struct Legend;
  void show(Legend& legend);

  std::vector<std::unique_ptr<Legend>> legends_;
  vtkNew<vtkRenderWindow> window_;  // off-screen, transparent, of the scene window's size
  vtkNew<vtkRenderer> renderer_;    // the legends
};

}  // namespace flexnav
