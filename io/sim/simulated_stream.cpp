#include "io/sim/simulated_stream.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "core/common/raw_counts.h"
#include "io/igtl/igtl_messages.h"
#include "io/transport/host_clock.h"

namespace flexnav {

void streamSimulation(VirtualDeviceSettings& device, const SimulationResult& result, std::size_t sensors,
                      const SimulationSettings& settings) {
  RawScale scale{settings.mems.accel.lsb, settings.mems.gyro.lsb, settings.mems.mag.lsb};
  if (scale.accel_mps2_per_count <= 0.0) scale = RawScale::icm20948();  // an unquantised model: the sensor's LSBs
  device.sensors = static_cast<int>(sensors);
  device.rate_hz = settings.rate_hz;
  device.frames = static_cast<std::uint64_t>(result.sample_times);
  device.samples = [&result, sensors, scale](std::uint64_t index) {
    std::vector<RawCounts> counts;
    counts.reserve(sensors);
    for (std::size_t k = 0; k < sensors; ++k) counts.push_back(rawCountsOf(result.imu[index * sensors + k], scale));
    return counts;
  };
}

std::function<void(std::uint64_t)> simulatedTracker(IgtlServer& tracker, const SimulationResult& result, double rate_hz,
                                                     double base_rate_hz, const Eigen::Isometry3d& world_to_tracker) {
  const auto every = static_cast<std::uint64_t>(std::max(1.0, std::round(rate_hz / base_rate_hz)));
  return [&tracker, &result, every, world_to_tracker](std::uint64_t index) {
    if (index % every != 0 || index >= result.base_poses.size()) return;
    const Pose& base = result.base_poses[index].second;
    const Eigen::Isometry3d base_to_world = base.isometry();
    const Eigen::Matrix4d m = (world_to_tracker * base_to_world).matrix();
    auto state = std::make_shared<IgtlState>();
    appendTransform(state->stream, "BaseToTracker", m, unixNow_us());
    state->received = std::chrono::steady_clock::now();
    tracker.publish(std::move(state));
  };
}

}  // namespace flexnav
