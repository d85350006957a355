#include "vtkFlexNavPlanReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "core/geometry/polyline.h"
#include "io/files/path_json.h"

#include <exception>

vtkStandardNewMacro(vtkFlexNavPlanReader);

vtkFlexNavPlanReader::vtkFlexNavPlanReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkFlexNavPlanReader::CanReadFile(const char* name)
{
  try
  {
    flexnav::readPlannedPath(name ? name : "");
    return 1;
  }
  catch (const std::exception&)
  {
    return 0;  // not a plan: ParaView offers the other readers
  }
}

int vtkFlexNavPlanReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  flexnav::Polyline plan;
  try
  {
    plan = flexnav::readPlannedPath(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const std::vector<double> arcs = flexnav::cumulativeArcLength(plan);
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> arc;
  arc->SetName("PlanArc");
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<int>(plan.size()));
  for (size_t i = 0; i < plan.size(); ++i)
  {
    line->InsertCellPoint(points->InsertNextPoint(plan[i].data()));
    arc->InsertNextValue(arcs[i]);
  }
  output->SetPoints(points);
  output->SetLines(line);
  output->GetPointData()->AddArray(arc);
  output->GetPointData()->SetActiveScalars("PlanArc");
  return 1;
}

void vtkFlexNavPlanReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
