#include "FlexNavShapePolyData.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

namespace flexnav
{
namespace
{
void AddCount(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fields->AddArray(array);
}
}

void ShapeToPolyData(const InstrumentShape& shape, const std::vector<double>& sensor_arcs_mm, vtkPolyData* output)
{
  const auto centreline = static_cast<vtkIdType>(shape.centreline.size());
  const auto sensors = static_cast<vtkIdType>(shape.sensor_positions_mm.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(centreline + sensors);
  vtkNew<vtkDoubleArray> arc;
  arc->SetName("ArcLength");
  arc->SetNumberOfTuples(centreline + sensors);
  vtkNew<vtkUnsignedCharArray> isSensor;
  isSensor->SetName("IsSensor");
  isSensor->SetNumberOfTuples(centreline + sensors);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(centreline);
  for (vtkIdType i = 0; i < centreline; ++i)
  {
    points->SetPoint(i, shape.centreline[i].position_mm.data());
    arc->SetValue(i, shape.centreline[i].arc_mm);
    isSensor->SetValue(i, 0);
    line->InsertCellPoint(i);
  }
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType s = 0; s < sensors; ++s)
  {
    const vtkIdType id = centreline + s;
    points->SetPoint(id, shape.sensor_positions_mm[s].data());
    arc->SetValue(id, s < static_cast<vtkIdType>(sensor_arcs_mm.size()) ? sensor_arcs_mm[s] : 0.0);
    isSensor->SetValue(id, 1);
    vertices->InsertNextCell(1, &id);
  }
  output->SetPoints(points);
  output->SetLines(line);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(arc);
  output->GetPointData()->AddArray(isSensor);
  output->GetPointData()->SetActiveScalars("ArcLength");
}

void AddShapeCounts(const ShapeCounts& counts, vtkPolyData* output)
{
  vtkFieldData* fields = output->GetFieldData();
  AddCount(fields, "Frames", static_cast<double>(counts.stats.frames));
  AddCount(fields, "CrcErrors", static_cast<double>(counts.stats.crc_errors));
  AddCount(fields, "DroppedFrames", static_cast<double>(counts.stats.dropped_frames));
  AddCount(fields, "OutOfOrder", static_cast<double>(counts.stats.out_of_order));
  AddCount(fields, "Resyncs", static_cast<double>(counts.stats.resyncs));
  AddCount(fields, "StatesDropped", static_cast<double>(counts.states_dropped));
  AddCount(fields, "Reconnects", counts.reconnects);
  AddCount(fields, "Sequence", counts.sequence);
  AddCount(fields, "TimeSeconds", counts.time_s);
}
}
