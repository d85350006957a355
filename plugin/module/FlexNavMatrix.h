#pragma once
// A FlexNav 4x4 From-to-To matrix (io/files/transform_json) applied to polydata with VTK's own
// vtkTransformPolyDataFilter: the transform filter and the recording reader (a recording that
// carries its InstrumentToModel) move their data the same way.
#include <Eigen/Core>

class vtkPolyData;

namespace flexnav
{
/// `output` = `input` moved by `matrix` (its inverse with `invert`), arrays and field data kept.
void MoveByMatrix(const Eigen::Matrix4d& matrix, bool invert, vtkPolyData* input, vtkPolyData* output);
}
