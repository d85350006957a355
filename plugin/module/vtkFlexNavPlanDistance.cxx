#include "vtkFlexNavPlanDistance.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "FlexNavLiveInput.h"

#include "core/geometry/plan_progress.h"

#include <exception>

vtkStandardNewMacro(vtkFlexNavPlanDistance);

namespace
{
// The points of the first polyline, in order; empty when there is none.
flexnav::Polyline FirstPolyline(vtkPolyData* data)
{
  flexnav::Polyline points;
  if (!data || data->GetNumberOfLines() == 0)
  {
    return points;
  }
  vtkNew<vtkIdList> ids;
  data->GetLines()->GetCellAtId(0, ids);
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    double p[3];
    data->GetPoint(ids->GetId(i), p);
    points.emplace_back(p[0], p[1], p[2]);
  }
  return points;
}

void AddValue(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}
}

vtkFlexNavPlanDistance::vtkFlexNavPlanDistance()
{
  this->SetNumberOfInputPorts(2);
}

void vtkFlexNavPlanDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkAlgorithm* plan = this->GetNumberOfInputConnections(1) > 0 ? this->GetInputAlgorithm(1, 0) : nullptr;
  os << indent << "Plan: " << (plan ? plan->GetClassName() : "(none)") << "\n";
}

bool vtkFlexNavPlanDistance::GetNeedsUpdate()
{
  return flexnav::InputIsNewer(this);
}

int vtkFlexNavPlanDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* instrument = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* plan_data = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  const flexnav::Polyline centreline = FirstPolyline(instrument);
  const flexnav::Polyline plan = FirstPolyline(plan_data);
  if (centreline.empty() || plan.size() < 2)
  {
    return 1;  // nothing to measure yet: not an error
  }
  // Every point of the instrument (the sensors too), then the tip's figures from the centreline.
  flexnav::Polyline all;
  for (vtkIdType i = 0; i < instrument->GetNumberOfPoints(); ++i)
  {
    double p[3];
    instrument->GetPoint(i, p);
    all.emplace_back(p[0], p[1], p[2]);
  }
  const flexnav::PlanProgress each = flexnav::planProgress(plan, all);
  const flexnav::PlanProgress tip = flexnav::planProgress(plan, {centreline.back()});
  output->ShallowCopy(instrument);
  vtkNew<vtkDoubleArray> distance, arc;
  distance->SetName("DistanceToPlan");
  arc->SetName("PlanArc");
  for (size_t i = 0; i < all.size(); ++i)
  {
    distance->InsertNextValue(each.distance_mm[i]);
    arc->InsertNextValue(each.plan_arc_mm[i]);
  }
  output->GetPointData()->AddArray(distance);
  output->GetPointData()->AddArray(arc);
  output->GetPointData()->SetActiveScalars("DistanceToPlan");
  vtkNew<vtkFieldData> fields;
  fields->DeepCopy(instrument->GetFieldData());
  AddValue(fields, "TipDistanceToPlan", tip.tip_distance_mm);
  AddValue(fields, "TipPlanArc", tip.tip_plan_arc_mm);
  AddValue(fields, "PlanRemaining", tip.remaining_mm);
  AddValue(fields, "PlanLength", tip.plan_length_mm);
  output->SetFieldData(fields);
  return 1;
}
