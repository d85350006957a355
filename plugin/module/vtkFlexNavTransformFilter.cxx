#include "vtkFlexNavTransformFilter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "FlexNavTransform.h"
#include "io/files/transform_json.h"

#include <exception>
#include <optional>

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
    const flexnav::NamedTransform applied = this->Invert ? file.inverse() : file;
    const std::optional<flexnav::NamedTransform> placed = flexnav::PlacementOf(input);
    if (placed && flexnav::PlacesAgain(*placed, applied))
    {
      this->WarnOfPlacingAgain(placed->name);
      output->ShallowCopy(input);
      return 1;
    }
    flexnav::MoveByTransform(applied, input, output);
    if (placed)  // moved on from where its registration put it
    {
      flexnav::AddPlacement(std::nullopt, output);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
  return 1;
}

// Once per file and placement: every time step would say it again.
void vtkFlexNavTransformFilter::WarnOfPlacingAgain(const std::string& placed_by)
{
  const std::string about = this->TransformFile + '\n' + std::to_string(this->Invert) + '\n' + placed_by;
  if (about == this->WarnedAbout)
  {
    return;
  }
  this->WarnedAbout = about;
  vtkWarningMacro(<< this->TransformFile << ": the input is already placed in the model by its recording's " << placed_by
                  << ", and this transform would place it there a second time, so the input passes through unchanged.");
}

void vtkFlexNavTransformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransformFile: " << this->TransformFile << "\n";
  os << indent << "Invert: " << this->Invert << "\n";
}
