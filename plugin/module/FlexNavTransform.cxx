#include "FlexNavTransform.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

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
}
