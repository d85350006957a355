#include "core/sim/chain_simulator.h"

#include <cmath>
#include <random>
#include <sstream>

#include "core/common/memory_bound.h"
#include "core/shape/shape_curve.h"

namespace flexnav {

namespace {

struct SensorErrorState {
  TriadErrors accel, gyro, mag;
};

std::vector<SensorErrorState> drawSensorErrors(const InstrumentConfig& instrument,
                                               const MemsSpec& spec, std::mt19937_64& rng) {
  std::vector<SensorErrorState> errors;
  for (size_t i = 0; i < instrument.sensors.size(); ++i) {
    TriadErrors accel(spec.accel, rng), gyro(spec.gyro, rng), mag(spec.mag, rng);
    errors.push_back({accel, gyro, mag});
  }
  return errors;
}

// Measured: `flexnav simulate --seconds 20` and `--seconds 120` (100 Hz, 32 sensors) peak at 155
// and 275 MB, 385 bytes a sample: the sample and its true pose hold 168, the text of imu.csv as it
// is written (reserved at 144 bytes a row) the rest. The truth centreline's text: 60 bytes a point.
constexpr double kImuCsvRowBytes = 220.0;
constexpr double kCentrelineCsvPointBytes = 60.0;

int sampleTimes(double duration_s, const SimulationSettings& settings) {
  return static_cast<int>(std::floor(duration_s * settings.rate_hz + 1e-9)) + 1;
}

int centrelineEvery(const SimulationSettings& settings) {
  return std::max(1, static_cast<int>(std::lround(settings.centreline_every_s * settings.rate_hz)));
}

}  // namespace

const TruthPose* truePoseAt(const SimulationResult& result, double rate_hz, int sensors, int sensor, double t_s) {
  const auto n = static_cast<size_t>(std::lround(t_s * rate_hz)) * sensors + sensor;
  return n < result.poses.size() ? &result.poses[n] : nullptr;
}

double simulationBytes(double duration_s, const InstrumentConfig& instrument, const SimulationSettings& settings) {
  const double times = std::floor(duration_s * settings.rate_hz) + 1.0;  // as a double: no overflow
  const double samples = times * static_cast<double>(instrument.sensors.size());
  const double centrelines = std::floor(times / centrelineEvery(settings)) + 1.0;
  const double points = std::floor(instrument.length_mm / settings.centreline_step_mm) + 2.0;
  return samples * (sizeof(ImuSample) + sizeof(TruthPose) + kImuCsvRowBytes) +
         times * sizeof(std::pair<double, Pose>) +
         centrelines * points * (sizeof(CentrelinePoint) + kCentrelineCsvPointBytes);
}

void checkSimulationBound(double duration_s, const InstrumentConfig& instrument, const SimulationSettings& settings) {
  std::ostringstream what;
  what.precision(4);
  what << "simulating " << settings.rate_hz << " Hz x " << duration_s << " s x " << instrument.sensors.size()
       << " sensors (a " << instrument.length_mm << " mm truth centreline every " << settings.centreline_every_s << " s)";
  checkMemoryBound(what.str(), simulationBytes(duration_s, instrument, settings));
}

std::vector<CentrelinePoint> sampleCentreline(const InstrumentMotion& motion, double length_mm,
                                              double t_s, double step_mm) {
  const std::vector<double> arcs = sampleArcs(length_mm, step_mm);
  const std::vector<Pose> frames = motion.segmentFrames(t_s, arcs);
  std::vector<CentrelinePoint> points(arcs.size());
  for (size_t i = 0; i < arcs.size(); ++i) points[i] = {arcs[i], frames[i].position_mm};
  return points;
}

SimulationResult simulateChain(const InstrumentMotion& motion, const InstrumentConfig& instrument,
                               const SimulationSettings& settings,
                               const std::function<void(double)>& progress) {
  validateInstrument(instrument);
  checkSimulationBound(motion.duration_s(), instrument, settings);
  std::mt19937_64 rng(settings.seed);
  std::vector<SensorErrorState> errors = drawSensorErrors(instrument, settings.mems, rng);
  SimulationResult result;
  for (size_t i = 0; i < errors.size(); ++i)
    result.sensor_errors.push_back({instrument.sensors[i].id, errors[i].accel.matrix(),
                                    errors[i].gyro.matrix(), errors[i].mag.matrix(),
                                    errors[i].accel.initialBias(), errors[i].gyro.initialBias(),
                                    errors[i].mag.initialBias()});

  const int count = sampleTimes(motion.duration_s(), settings);
  const int centreline_every = centrelineEvery(settings);
  result.sample_times = count;
  result.imu.reserve(count * instrument.sensors.size());
  result.poses.reserve(count * instrument.sensors.size());
  for (int n = 0; n < count; ++n) {
    const double t = n / settings.rate_hz;
    const std::vector<IdealReading> ideal = idealReadings(motion, instrument, settings.earth, t);
    for (size_t i = 0; i < ideal.size(); ++i) {
      bool saturated = false;
      ImuSample sample;
      sample.t_s = t;
      sample.sensor = instrument.sensors[i].id;
      sample.accel_mps2 = errors[i].accel.measure(ideal[i].accel_mps2, settings.rate_hz, rng, &saturated);
      sample.gyro_radps = errors[i].gyro.measure(ideal[i].gyro_radps, settings.rate_hz, rng, &saturated);
      sample.mag_uT = errors[i].mag.measure(ideal[i].mag_uT, settings.rate_hz, rng, &saturated);
      result.saturated_samples += saturated ? 1 : 0;
      sample.clipped = saturated;
      result.imu.push_back(sample);
      result.poses.push_back({t, sample.sensor, ideal[i].sensor_to_world});
    }
    result.base_poses.emplace_back(t, motion.segmentFrames(t, {0.0}).front());
    if (n % centreline_every == 0)
      result.centrelines.push_back(
          {t, sampleCentreline(motion, instrument.length_mm, t, settings.centreline_step_mm)});
    if (progress && n % 500 == 0) progress(static_cast<double>(n) / count);
  }
  if (progress) progress(1.0);
  return result;
}

}  // namespace flexnav
