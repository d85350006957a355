#pragma once
// Grabs a rendered VTK window and writes it as PNG, atomically.
class vtkRenderWindow;

namespace flexnav {

/// Returns the number of pixels that differ from `background` (RGB in 0..1), so that callers
/// can refuse a blank picture.
long writeWindowPng(vtkRenderWindow* window, const double background[3], const char* png_path);

}  // namespace flexnav
