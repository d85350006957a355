// The one conversion both FlexNav shape sources share: a shape (core/shape/shape_reconstructor.h) and the stream's
// counts into a vtkPolyData. Private to the module (not wrapped): it speaks FlexNav's C++ types.
#ifndef FlexNavShapePolyData_h
#define FlexNavShapePolyData_h

#include <cstdint>
#include <vector>

#include "core/shape/shape_quality.h"
#include "core/shape/shape_reconstructor.h"
#include "io/protocol/frame_decoder.h"

class vtkPolyData;

namespace flexnav
{
/// The centreline as one polyline (points 0 .. n-1, proximal to distal) followed by the sensors
/// as vertices; point arrays "ArcLength" (mm) on both, "IsSensor" (0/1) to tell them apart and
/// "Sigma_mm" (the estimated 1-sigma position error there; at a sensor, the centreline's at its arc).
void ShapeToPolyData(const InstrumentShape& shape, const std::vector<double>& sensor_arcs_mm, vtkPolyData* output);

/// What a consumer wants beside the shape, as field data (one tuple each): "Frames",
/// "CrcErrors", "DroppedFrames", "OutOfOrder", "Resyncs" from the decoder, and the extras given.
struct ShapeCounts
{
  DecoderStats stats;
  std::uint64_t states_dropped = 0;
  int reconnects = 0;
  int sequence = -1;     // of the frame the shape belongs to; -1: no shape yet
  double time_s = 0.0;   // stream time of that frame
};
void AddShapeCounts(const ShapeCounts& counts, vtkPolyData* output);

/// The shape's quality (core/shape/shape_quality.h) as field data: "ShapeTrusted" (int 0/1),
/// "ShapeTipSigma_mm" (double; NaN where the method has no estimate), "ShapeDoubts" (string,
/// "" when none).
void AddShapeQuality(const ShapeQuality& quality, vtkPolyData* output);
}

#endif
