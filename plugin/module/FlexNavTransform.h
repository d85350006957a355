#pragma once
// A FlexNav named transform (core/registration/transform_graph.h, read from the JSON that
// io/files/transform_json reads) applied to polydata with VTK's own vtkTransformPolyDataFilter:
// the transform filter and the recording reader (a recording that carries its InstrumentToModel)
// move their data the same way. Data a recording's registration placed in the model says so in
// its field data, so that the transform filter does not place it there a second time.
#include <optional>

#include "core/registration/transform_graph.h"

class vtkPolyData;

namespace flexnav
{
/// `output` = `input` (in the transform's From frame) moved into its To frame, arrays and field data kept.
void MoveByTransform(const NamedTransform& from_to, vtkPolyData* input, vtkPolyData* output);

/// The registration that placed `output` in the model, as field data: "PlacedInModel" (int: 1,
/// or 0 without one), "PlacedInModelBy" (string: its name, e.g. "TrackerToModel"; "" without one)
/// and "PlacedInModelMatrix" (16 doubles, row-major, mm).
void AddPlacement(const std::optional<NamedTransform>& to_model, vtkPolyData* output);
/// The registration that `input`'s field data says placed it in the model; none without one.
std::optional<NamedTransform> PlacementOf(vtkPolyData* input);
/// Whether `applied` would place data that `placed` put in the model there again: its matrix is
/// `placed`'s, or it is named for a move into `placed`'s To frame from another frame.
bool PlacesAgain(const NamedTransform& placed, const NamedTransform& applied);
}
