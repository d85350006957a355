#include "vtkFlexNavTransformFilter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "FlexNavTransform.h"
#include "io/files/transform_json.h"

#include <exception>

vtkStandardNewMacro(vtkFlexNavTransformFilter);

int vtkFlexNavTransformFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  if (this->TransformFile.empty())
  {
    vtkErrorMacro("no TransformFile given (the JSON that flexnav register or frames writes)");
    return 1;
  }
  try
  {
    // A file without a FromToTo name is named for what it does here: the input into the output.
    const flexnav::NamedTransform file =
      flexnav::readNamedTransform(this->TransformFile, this->Invert ? "OutputToInput" : "InputToOutput");
    flexnav::MoveByTransform(this->Invert ? file.inverse() : file, input, output);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
  return 1;
}

void vtkFlexNavTransformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransformFile: " << this->TransformFile << "\n";
  os << indent << "Invert: " << this->Invert << "\n";
}
