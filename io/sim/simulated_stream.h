#pragma once
// A simulated procedure as the hardware would deliver it: the virtual microcontroller sending the
// run's samples as int16 counts (io/sim/virtual_device.h), and the optical tracker sending
// the base's pose over OpenIGTLink as PlusServer does (TRANSFORM BaseToTracker).
#include <cstdint>
#include <functional>

#include <Eigen/Geometry>

#include "core/sim/chain_simulator.h"
#include "io/sim/virtual_device.h"
#include "io/igtl/igtl_server.h"

namespace flexnav {

/// Sets `device` to stream `result` (every instant of its `sensors` sensors, counted with the
/// simulation's LSBs) at the simulation's rate.
void streamSimulation(VirtualDeviceSettings& device, const SimulationResult& result, std::size_t sensors,
                      const SimulationSettings& settings);

/// A per-frame hook for VirtualDeviceSettings::on_frame_due: every frame at `base_rate_hz`, the
/// base's pose at that instant, in the tracker's frame (`world_to_tracker` from the simulation's),
/// published on `tracker`, stamped when it goes out. The result and the server must outlive the stream.
std::function<void(std::uint64_t)> simulatedTracker(IgtlServer& tracker, const SimulationResult& result, double rate_hz,
                                                     double base_rate_hz,
                                                     const Eigen::Isometry3d& world_to_tracker = Eigen::Isometry3d::Identity());

}  // namespace flexnav
