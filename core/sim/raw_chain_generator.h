#pragma once
// Raw counts of a chain of N sensors, cheap enough for a virtual microcontroller to produce 64
// sensors at 1 kHz in real time (the full chain simulator integrates the instrument's motion and
// is far slower). Each sensor rocks about its own fixed axis (a few degrees, a fraction of a
// hertz) under the Earth's gravity and field; the readings go through the same MEMS error model
// and quantisation as the chain simulator, so the counts have the same scaling.
#include <random>
#include <vector>

#include "core/common/raw_counts.h"
#include "core/sim/earth_model.h"
#include "core/sim/mems_error_model.h"

namespace flexnav {

class RawChainGenerator {
 public:
  /// `spec` must quantise (lsb > 0 on all three triads).
  RawChainGenerator(int sensors, double rate_hz, const MemsSpec& spec, const EarthModel& earth,
                    std::uint64_t seed);
  /// The counts of every sensor at sample `index` (time index / rate_hz); call in order.
  std::vector<RawCounts> sample(std::uint64_t index);

 private:
  struct Rocking {
    Eigen::Vector3d axis;   // unit, world frame
    double amplitude_rad;
    double frequency_hz;
    double phase_rad;
    TriadErrors accel, gyro, mag;
  };
  double rate_hz_;
  MemsSpec spec_;
  EarthModel earth_;
  std::mt19937_64 rng_;
  std::vector<Rocking> sensors_;
};

}  // namespace flexnav
