#pragma once
// Grabs a rendered VTK window as PNG: in memory, or written atomically.
#include <string>

class vtkRenderWindow;

namespace flexnav {

struct WindowPng {
  std::string bytes;  // the PNG file
  long lit = 0;       // pixels that differ from the background
};

/// `background` is RGB in 0..1.
WindowPng windowPng(vtkRenderWindow* window, const double background[3]);

/// Returns the number of pixels that differ from `background` (RGB in 0..1), so that callers
/// can refuse a blank picture.
long writeWindowPng(vtkRenderWindow* window, const double background[3], const char* png_path);

}  // namespace flexnav
