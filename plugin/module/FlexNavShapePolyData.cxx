#include "FlexNavShapePolyData.h"

#include <algorithm>

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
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

// The centreline's position error at `arc_mm`, linearly between its samples.
double SigmaAtArc(const std::vector<CentrelineSample>& centreline, double arc_mm)
{
  if (centreline.empty())
  {
    return 0.0;
  }
  for (std::size_t i = 1; i < centreline.size(); ++i)
  {
    const CentrelineSample& a = centreline[i - 1];
    const CentrelineSample& b = centreline[i];
    if (arc_mm <= b.arc_mm && b.arc_mm > a.arc_mm)
    {
      const double f = std::max(0.0, (arc_mm - a.arc_mm) / (b.arc_mm - a.arc_mm));
      return a.uncertainty_mm + f * (b.uncertainty_mm - a.uncertainty_mm);
    }
  }
  return centreline.back().uncertainty_mm;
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
  vtkNew<vtkDoubleArray> sigma;
  sigma->SetName("Sigma_mm");
  sigma->SetNumberOfTuples(centreline + sensors);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(centreline);
  for (vtkIdType i = 0; i < centreline; ++i)
  {
    points->SetPoint(i, shape.centreline[i].position_mm.data());
    arc->SetValue(i, shape.centreline[i].arc_mm);
    isSensor->SetValue(i, 0);
    sigma->SetValue(i, shape.centreline[i].uncertainty_mm);
    line->InsertCellPoint(i);
  }
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType s = 0; s < sensors; ++s)
  {
    const vtkIdType id = centreline + s;
    points->SetPoint(id, shape.sensor_positions_mm[s].data());
    const double sensorArc = s < static_cast<vtkIdType>(sensor_arcs_mm.size()) ? sensor_arcs_mm[s] : 0.0;
    arc->SetValue(id, sensorArc);
    isSensor->SetValue(id, 1);
    sigma->SetValue(id, SigmaAtArc(shape.centreline, sensorArc));
    vertices->InsertNextCell(1, &id);
  }
  output->SetPoints(points);
  output->SetLines(line);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(arc);
  output->GetPointData()->AddArray(isSensor);
  output->GetPointData()->AddArray(sigma);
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

void AddShapeQuality(const ShapeQuality& quality, vtkPolyData* output)
{
  vtkFieldData* fields = output->GetFieldData();
  vtkNew<vtkIntArray> trusted;
  trusted->SetName("ShapeTrusted");
  trusted->SetNumberOfTuples(1);
  trusted->SetValue(0, quality.trusted ? 1 : 0);
  fields->AddArray(trusted);
  AddCount(fields, "ShapeTipSigma_mm", quality.tip_error_mm);
  vtkNew<vtkStringArray> doubts;
  doubts->SetName("ShapeDoubts");
  doubts->SetNumberOfValues(1);
  doubts->SetValue(0, describeDoubts(quality.doubts));
  fields->AddArray(doubts);
}
}
