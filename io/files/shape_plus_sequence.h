#pragma once
// The instrument's shapes as a PLUS sequence (io/files/plus_sequence.h): per shape, every
// sensor's pose (SensorNNToTracker: its position, and the centreline's frame there: x along the
// shaft) and the base's (BaseToTracker: arc 0). "Tracker" is the frame the shapes are in. The
// sensors' poses of a shape not to be trusted (core/shape/shape_quality.h) are written INVALID; the
// base's stay OK (they are the tracker's, not the chain's).
#include <vector>

#include "core/shape/shape_tracker.h"
#include "io/files/plus_sequence.h"

namespace flexnav {

/// `sensor_arcs_mm`: the instrument's sensor arcs, in its order (one per sensor position).
PlusSequence plusSequenceOfShapes(const std::vector<TimedShape>& shapes, const std::vector<double>& sensor_arcs_mm);

}  // namespace flexnav
