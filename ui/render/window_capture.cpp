#include "ui/render/window_capture.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

namespace flexnav {

WindowPng windowPng(vtkRenderWindow* window, const double background[3]) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  return imagePng(grab->GetOutput(), background);
}

WindowPng imagePng(vtkImageData* image, const double background[3]) {
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int components = pixels->GetNumberOfComponents(), colours = std::min(3, components);
  int background_byte[3];
  for (int c = 0; c < 3; ++c) background_byte[c] = static_cast<int>(std::lround(255.0 * background[c]));
  const unsigned char* pixel = pixels->GetPointer(0);
  WindowPng png;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i, pixel += components)
    for (int c = 0; c < colours; ++c)
      if (std::abs(pixel[c] - background_byte[c]) > 5) {  // 0.02 of full scale
        ++png.lit;
        break;
      }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  png.bytes.assign(reinterpret_cast<const char*>(bytes->GetPointer(0)), static_cast<size_t>(bytes->GetNumberOfTuples()));
  return png;
}

}  // namespace flexnav
