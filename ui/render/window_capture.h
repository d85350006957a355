#pragma once
// A rendered VTK window, or an image grabbed from one, as PNG bytes in memory, with the count of
// pixels that differ from the background so that callers can refuse a blank picture.
#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace flexnav {

struct WindowPng {
  std::string bytes;  // the PNG file
  long lit = 0;       // pixels that differ from the background
};

/// `background` is RGB in 0..1.
WindowPng windowPng(vtkRenderWindow* window, const double background[3]);
/// The same from an image already grabbed (a renderer that also feeds a video grabs once).
WindowPng imagePng(vtkImageData* image, const double background[3]);

}  // namespace flexnav
