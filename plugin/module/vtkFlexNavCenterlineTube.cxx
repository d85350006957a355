#include "vtkFlexNavCenterlineTube.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkGlyph3D.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTubeFilter.h"

#include "FlexNavLiveInput.h"

#include "core/geometry/polyline.h"

vtkStandardNewMacro(vtkFlexNavCenterlineTube);

vtkFlexNavCenterlineTube::vtkFlexNavCenterlineTube()
  : Radius(6.5)
  , NumberOfSides(16)
  , BeadScale(1.35)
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
  if (vtkDataArray* given = input->GetPointData()->GetArray("ArcLength"))
  {
    arc->DeepCopy(given);  // the sensors' own arcs: no line visits their points
    arc->SetName("ArcLength");
  }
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

bool vtkFlexNavCenterlineTube::GetNeedsUpdate()
{
  return flexnav::InputIsNewer(this);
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
  if (this->BeadScale <= 0.0 || input->GetNumberOfVerts() == 0)
  {
    output->ShallowCopy(tube->GetOutput());
    return 1;
  }
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(tube->GetOutputPort());
  both->AddInputData(this->Beads(withArc));
  both->Update();
  output->ShallowCopy(both->GetOutput());
  return 1;
}

vtkSmartPointer<vtkPolyData> vtkFlexNavCenterlineTube::Beads(vtkPolyData* withArc)
{
  vtkNew<vtkPoints> points;  // the vertices' points alone, with their arrays
  vtkNew<vtkPolyData> sensors;
  sensors->GetPointData()->CopyAllocate(withArc->GetPointData(), withArc->GetNumberOfVerts());
  vtkNew<vtkIdList> ids;
  auto verts = withArc->GetVerts();
  for (verts->InitTraversal(); verts->GetNextCell(ids);)
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      const vtkIdType at = points->InsertNextPoint(withArc->GetPoint(ids->GetId(i)));
      sensors->GetPointData()->CopyData(withArc->GetPointData(), ids->GetId(i), at);
    }
  }
  sensors->SetPoints(points);
  vtkNew<vtkSphereSource> bead;
  bead->SetRadius(this->BeadScale * this->Radius);
  bead->SetThetaResolution(16);
  bead->SetPhiResolution(12);
  vtkNew<vtkGlyph3D> beads;
  beads->SetInputData(sensors);
  beads->SetSourceConnection(bead->GetOutputPort());
  beads->SetScaleModeToDataScalingOff();
  beads->OrientOff();
  beads->Update();
  vtkSmartPointer<vtkPolyData> result = beads->GetOutput();
  return result;
}

void vtkFlexNavCenterlineTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << " mm\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
  os << indent << "BeadScale: " << this->BeadScale << "\n";
}
