#include "FlexNavTransform.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>

namespace flexnav
{
void MoveByTransform(const NamedTransform& from_to, vtkPolyData* input, vtkPolyData* output)
{
  vtkNew<vtkMatrix4x4> vtk_matrix;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      vtk_matrix->SetElement(r, c, from_to.matrix(r, c));
    }
  }
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(vtk_matrix);
  vtkNew<vtkTransformPolyDataFilter> apply;
  apply->SetInputData(input);
  apply->SetTransform(transform);
  apply->Update();
  output->ShallowCopy(apply->GetOutput());
}

void AddPlacement(const std::optional<NamedTransform>& to_model, vtkPolyData* output)
{
  vtkFieldData* fields = output->GetFieldData();
  vtkNew<vtkIntArray> placed;
  placed->SetName("PlacedInModel");
  placed->SetNumberOfTuples(1);
  placed->SetValue(0, to_model ? 1 : 0);
  fields->AddArray(placed);
  vtkNew<vtkStringArray> by;
  by->SetName("PlacedInModelBy");
  by->SetNumberOfValues(1);
  by->SetValue(0, to_model ? to_model->name : "");
  fields->AddArray(by);
  fields->RemoveArray("PlacedInModelMatrix");
  if (!to_model)
  {
    return;
  }
  vtkNew<vtkDoubleArray> matrix;
  matrix->SetName("PlacedInModelMatrix");
  matrix->SetNumberOfTuples(16);
  for (int i = 0; i < 16; ++i)
  {
    matrix->SetValue(i, to_model->matrix(i / 4, i % 4));
  }
  fields->AddArray(matrix);
}

std::optional<NamedTransform> PlacementOf(vtkPolyData* input)
{
  vtkFieldData* fields = input->GetFieldData();
  vtkIntArray* placed = vtkIntArray::SafeDownCast(fields->GetAbstractArray("PlacedInModel"));
  vtkStringArray* by = vtkStringArray::SafeDownCast(fields->GetAbstractArray("PlacedInModelBy"));
  vtkDoubleArray* matrix = vtkDoubleArray::SafeDownCast(fields->GetAbstractArray("PlacedInModelMatrix"));
  if (!placed || !by || !matrix || placed->GetNumberOfTuples() < 1 || placed->GetValue(0) != 1 ||
    by->GetNumberOfValues() < 1 || matrix->GetNumberOfTuples() != 16)
  {
    return std::nullopt;
  }
  NamedTransform to_model;
  to_model.name = by->GetValue(0);
  for (int i = 0; i < 16; ++i)
  {
    to_model.matrix(i / 4, i % 4) = matrix->GetValue(i);
  }
  return to_model;
}

bool PlacesAgain(const NamedTransform& placed, const NamedTransform& applied)
{
  const double scale = std::max(1.0, placed.matrix.cwiseAbs().maxCoeff());
  if ((placed.matrix - applied.matrix).cwiseAbs().maxCoeff() <= 1e-9 * scale)
  {
    return true;
  }
  if (!TransformGraph::isTransformName(placed.name) || !TransformGraph::isTransformName(applied.name))
  {
    return false;
  }
  const auto [from, into] = TransformGraph::split(applied.name);
  return into == TransformGraph::split(placed.name).second && from != into;
}
}
