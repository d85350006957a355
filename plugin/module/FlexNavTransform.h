#pragma once
// A FlexNav named transform (core/registration/transform_graph.h, read from the JSON that
// io/files/transform_json reads) applied to polydata with VTK's own vtkTransformPolyDataFilter:
// the transform filter and the recording reader (a recording that carries its InstrumentToModel)
// move their data the same way.
#include "core/registration/transform_graph.h"

class vtkPolyData;

namespace flexnav
{
/// `output` = `input` (in the transform's From frame) moved into its To frame, arrays and field data kept.
void MoveByTransform(const NamedTransform& from_to, vtkPolyData* input, vtkPolyData* output);
}
