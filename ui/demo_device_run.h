#pragma once
// The demo's procedure through the whole live path: the virtual microcontroller streams the
// simulated insertion over a pseudo-terminal while the simulated optical tracker sends the base
// over OpenIGTLink (io/devices/simulated_stream.h); the stream processor, the ParaView device
// source's engine, records both and makes the live shape of every frame. The live shapes at the
// truth's times are kept, to judge the live view against the truth.
#include <string>
#include <vector>

#include "core/shape/shape_tracker.h"
#include "core/sim/chain_simulator.h"
#include "io/devices/virtual_device.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/stream_processor.h"

namespace flexnav {

struct DeviceRunResult {
  VirtualDeviceCounts sent;
  StreamProcessorCounts received;
  std::vector<TimedShape> live;     // at the truth's times, where the frame of that instant got a shape
  std::vector<double> latencies_ms; // from a frame's last byte written to its live shape taken
};

/// Streams `result` (`settings` its simulation's) at `speed` times real time, recorded to
/// `record_path`. Throws std::runtime_error when the live path fails.
DeviceRunResult runThroughDevice(const SimulationResult& result, const SimulationSettings& settings, ChainShapeSetup setup,
                                 double speed, const std::string& record_path);

}  // namespace flexnav
