#pragma once
// A simulated procedure through the whole live path: the virtual microcontroller streams the
// insertion over a pseudo-terminal while the simulated optical tracker sends the base over
// OpenIGTLink (io/sim/simulated_stream.h); the stream processor, the ParaView device source's
// engine, records both and makes the live shape of every frame. The live shapes at the truth's
// times are kept, to judge the live view against the truth.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/registration/transform_graph.h"
#include "core/shape/shape_tracker.h"
#include "core/sim/chain_simulator.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/stream_processor.h"
#include "io/sim/virtual_device.h"

namespace flexnav {

struct DeviceRunResult {
  VirtualDeviceCounts sent;
  StreamProcessorCounts received;
  std::vector<TimedShape> live;     // at the truth's times, where the frame of that instant got a shape
  std::vector<double> latencies_ms; // from a frame's last byte written to its live shape taken
};

struct DeviceRunSettings {
  double speed = 1.0;       // times real time
  std::string record_path;  // where the stream processor records
  Eigen::Isometry3d model_to_tracker = Eigen::Isometry3d::Identity();  // the tracker sends the base in its own frame
  NamedTransform record_shapes_to_model;  // stored in the recording: its shapes (on the tracked base) into the model
};

/// Streams `result` (`settings` its simulation's, `setup` its instrument's) through the live
/// path. Throws std::runtime_error when the live path fails.
DeviceRunResult runThroughDevice(const SimulationResult& result, const SimulationSettings& settings, ChainShapeSetup setup,
                                 const DeviceRunSettings& run);

}  // namespace flexnav
