#include "vtkFlexNavCenterlineTube.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTubeFilter.h"

#include "core/geometry/polyline.h"

vtkStandardNewMacro(vtkFlexNavCenterlineTube);

vtkFlexNavCenterlineTube::vtkFlexNavCenterlineTube()
  : Radius(6.5)
  , NumberOfSides(16)
{
}

namespace
{
// Arc length along each polyline cell, written to the points the cell visits.
vtkNew<vtkDoubleArray> ArcLengthOfLines(vtkPolyData* input)
{
  vtkNew<vtkDoubleArray> arc;
  arc->SetName("ArcLength");
  arc->SetNumberOfTuples(input->GetNumberOfPoints());
  arc->Fill(0.0);
  vtkNew<vtkIdList> ids;
  auto lines = input->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(ids);)
  {
    flexnav::Polyline points;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double p[3];
      input->GetPoint(ids->GetId(i), p);
      points.emplace_back(p[0], p[1], p[2]);
    }
    const std::vector<double> lengths = flexnav::cumulativeArcLength(points);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      arc->SetValue(ids->GetId(i), lengths[i]);
    }
  }
  return arc;
}
}

int vtkFlexNavCenterlineTube::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    // Nothing to show yet, or a rank that holds no piece (mpirun pvbatch): not an error.
    output->Initialize();
    return 1;
  }
  if (input->GetNumberOfLines() == 0)
  {
    vtkErrorMacro("Input has no polylines: a centreline is needed.");
    return 0;
  }
  vtkNew<vtkPolyData> withArc;
  withArc->ShallowCopy(input);
  withArc->GetPointData()->AddArray(ArcLengthOfLines(input));
  withArc->GetPointData()->SetActiveScalars("ArcLength");

  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(withArc);
  tube->SetRadius(this->Radius);
  tube->SetNumberOfSides(this->NumberOfSides);
  tube->CappingOn();
  tube->Update();
  output->ShallowCopy(tube->GetOutput());
  return 1;
}

void vtkFlexNavCenterlineTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << " mm\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
}
