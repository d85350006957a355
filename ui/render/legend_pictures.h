#pragma once
// The scene's legends (colour scales with their titles and labels) drawn, between the scene's
// frames, alone in the scene's window on a transparent background, each read back from the
// rectangle it lays itself out in as a picture and shown as one textured rectangle; drawn and read
// again only when a legend changes (its table's range or colours, its title, its text). On a
// software renderer a scale drawn directly costs every frame the layout checks and drawing of its
// bar and of six text textures; its picture is one. The pictures keep their colours premultiplied
// by coverage, as blending over a transparent background leaves them, and are blended as such: the
// scene looks as with the legends drawn over it (within rounding, a unit of 255).
#include <memory>
#include <vector>

#include <vtkNew.h>

class vtkRenderWindow;
class vtkRenderer;
class vtkScalarBarActor;

namespace flexnav {

class LegendPictures {
 public:
  /// Draws in `window` (the scene's, which outlives this; its other renderers held off meanwhile).
  explicit LegendPictures(vtkRenderWindow* window);
  ~LegendPictures();
  LegendPictures(const LegendPictures&) = delete;
  LegendPictures& operator=(const LegendPictures&) = delete;

  /// Shows `legend` as a picture in `overlay` (the scene's 2D layer, the window's size).
  void add(vtkScalarBarActor* legend, vtkRenderer* overlay);
  /// Draws anew the pictures of the legends changed since they were drawn: call before the window's
  /// frame, which draws over what this leaves in it. Needs a display.
  void update();

 private:
  struct Legend;
  void drawAlone();
  void show(Legend& legend);

  std::vector<std::unique_ptr<Legend>> legends_;
  vtkRenderWindow* window_;
  vtkNew<vtkRenderer> renderer_;  // the legends, on a transparent background; drawn only by update()
};

}  // namespace flexnav
