#include "vtkFlexNavTransformFilter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "FlexNavMatrix.h"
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
  Eigen::Matrix4d matrix;
  try
  {
    matrix = flexnav::readTransformJson(this->TransformFile);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }
  flexnav::MoveByMatrix(matrix, this->Invert, input, output);
  return 1;
}

void vtkFlexNavTransformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransformFile: " << this->TransformFile << "\n";
  os << indent << "Invert: " << this->Invert << "\n";
}
