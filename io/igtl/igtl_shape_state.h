#pragma once
// One shape as the OpenIGTLink state every client gets (io/igtl/igtl_server.h): a TRANSFORM per
// sensor (Sensor07ToTracker), the base (BaseToTracker), the centreline as POLYDATA `Centreline`,
// the shape's quality as STATUS `ShapeQuality` (OK "tip sigma 3.1 mm", or a generic error (2)
// "NOT TRUSTED: tip sigma 80 mm: why", its subcode the ShapeDoubt bits); and for clients that
// asked, one TDATA `FlexNav` whose elements are the sensors' transforms.
#include <chrono>
#include <cstdint>
#include <vector>

#include "core/shape/shape_quality.h"
#include "core/shape/shape_reconstructor.h"
#include "io/igtl/igtl_server.h"

namespace flexnav {

/// `sensor_arcs_mm`: the instrument's, one per sensor position; `unix_us`: the frame's time.
/// `with_tdata` false: no TDATA (no client asked for it; packing it costs a third of the time).
IgtlState igtlStateOfShape(const InstrumentShape& shape, const ShapeQuality& quality, const std::vector<double>& sensor_arcs_mm,
                           std::uint64_t unix_us, std::chrono::steady_clock::time_point received,
                           bool with_tdata = true);

}  // namespace flexnav
