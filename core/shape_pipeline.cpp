#include "core/shape_pipeline.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/cradle_reference.h"
#include "core/shape_paper.h"
#include "core/trajectory.h"

namespace flexnav {

namespace {

using Chain = std::vector<const std::vector<ImuSample>*>;  // in the instrument's sensor order

Chain chainInSensorOrder(const InstrumentConfig& instrument, const std::map<int, std::vector<ImuSample>>& samples) {
  Chain chain;
  for (const SensorMount& sensor : instrument.sensors) {
    const auto found = samples.find(sensor.id);
    if (found == samples.end()) throw std::invalid_argument("sensor " + std::to_string(sensor.id) + " has no samples");
    for (const ImuSample& s : found->second)
      if (!(s.accel_mps2.allFinite() && s.gyro_radps.allFinite() && s.mag_uT.allFinite() && std::isfinite(s.t_s)))
        throw std::invalid_argument("sensor " + std::to_string(sensor.id) + " has a non-finite sample at t = " +
                                    std::to_string(s.t_s) + " s");
    chain.push_back(&found->second);
  }
  const std::vector<ImuSample>& first = *chain.front();
  if (first.size() < 2) throw std::invalid_argument("the shape needs at least two samples per sensor");
  for (size_t i = 1; i < chain.size(); ++i) {
    bool same = chain[i]->size() == first.size();
    for (size_t n = 0; same && n < first.size(); ++n) same = std::abs((*chain[i])[n].t_s - first[n].t_s) < 1e-6;
    if (!same)
      throw std::invalid_argument("sensor " + std::to_string(instrument.sensors[i].id) +
                                  "'s sample times differ from sensor " + std::to_string(instrument.sensors[0].id) + "'s");
  }
  return chain;
}

Pose baseAt(const PoseTrack& base, const InstrumentConfig& instrument, double t_s) {
  return base.empty() ? instrument.base : base.at(t_s);
}

// In the cradle the shaft is straight along the base's x axis.
Eigen::Quaterniond cradleSensorToWorld(const Pose& base, const SensorMount& sensor) {
  return (base.orientation * sensor.sensor_to_segment).normalized();
}

// Output times: from `start` every `every_s`, taken at the first sample at or after each.
class OutputClock {
 public:
  OutputClock(double start_s, double every_s) : next_s_(start_s), every_s_(every_s) {}
  bool due(double t_s) {
    if (t_s < next_s_ - 1e-9) return false;
    while (next_s_ <= t_s + 1e-9) next_s_ += every_s_;
    return true;
  }
 private:
  double next_s_, every_s_;
};

std::vector<TimedShape> orientationShapes(const InstrumentConfig& instrument, const Chain& chain, const PoseTrack& base,
                                          const ShapePipelineSettings& settings,
                                          const std::function<void(double)>& progress) {
  const ShapeReconstructor reconstructor(instrument, settings.method, settings.shape);
  const std::vector<ImuSample>& times = *chain.front();
  const size_t sensors = chain.size();
  ChainOrientation orientation(sensors, settings.orientation);
  std::vector<OrientationCorrection> corrections(sensors);
  bool referenced = settings.cradle_s <= 0.0;
  OutputClock clock(times.front().t_s, settings.every_s);
  std::vector<TimedShape> shapes;
  std::vector<const ImuSample*> row(sensors);
  for (size_t n = 0; n < times.size(); ++n) {
    for (size_t i = 0; i < sensors; ++i) row[i] = &(*chain[i])[n];
    orientation.update(row, samplePeriod_s(times, n));
    const double t = times[n].t_s;
    const bool cradle_ends = n + 1 == times.size() || times[n + 1].t_s - times.front().t_s > settings.cradle_s;
    if (!referenced && cradle_ends) {
      if (!orientation.atRest())
        throw std::invalid_argument("the instrument did not rest in its cradle for the first " +
                                    std::to_string(settings.cradle_s) + " s (a cradle time of 0 goes without it)");
      for (size_t i = 0; i < sensors; ++i)
        corrections[i] = cradleCorrection(orientation.orientation(i),
                                          cradleSensorToWorld(baseAt(base, instrument, t), instrument.sensors[i]));
      referenced = true;
      clock = OutputClock(t, settings.every_s);
    }
    if (referenced && clock.due(t)) {
      std::vector<Eigen::Quaterniond> sensor_to_world(sensors);
      for (size_t i = 0; i < sensors; ++i) sensor_to_world[i] = corrections[i].apply(orientation.orientation(i));
      shapes.push_back({t, reconstructor.reconstruct(baseAt(base, instrument, t), sensor_to_world)});
    }
    if (progress && n % 1000 == 0) progress(static_cast<double>(n) / times.size());
  }
  return shapes;
}

std::vector<TimedShape> paperShapes(const InstrumentConfig& instrument, const Chain& chain, const PoseTrack& base,
                                    const ShapePipelineSettings& settings) {
  if (settings.cradle_s <= 0.0) throw std::invalid_argument("the paper's method needs the still start in the cradle (eq. 2)");
  const std::vector<ImuSample>& times = *chain.front();
  const Pose start_base = baseAt(base, instrument, times.front().t_s);
  const std::vector<double> arcs = instrument.sensorArcs_mm();
  std::vector<std::vector<TrajectoryPoint>> trajectories;
  std::vector<Eigen::Vector3d> start_mm;
  std::vector<Eigen::Quaterniond> start_orientation;
  for (size_t i = 0; i < chain.size(); ++i) {
    trajectories.push_back(integrateTrajectory(*chain[i], TrajectoryMethod::kPaper, samplesWithin(*chain[i], settings.cradle_s)));
    start_mm.push_back(start_base.transformPoint(arcs[i] * Eigen::Vector3d::UnitX()));
    start_orientation.push_back(cradleSensorToWorld(start_base, instrument.sensors[i]));
  }
  std::vector<TimedShape> shapes;
  OutputClock clock(times.front().t_s, settings.every_s);
  for (size_t n = 0; n < times.size(); ++n) {
    if (!clock.due(times[n].t_s)) continue;
    TimedShape timed{times[n].t_s, {}};
    for (size_t i = 0; i < chain.size(); ++i)
      timed.shape.sensor_positions_mm.push_back(start_mm[i] + start_orientation[i] * trajectories[i][n].position_mm);
    const Pose b = baseAt(base, instrument, timed.t_s);
    timed.shape.centreline = splineCentreline(b.position_mm, b.orientation * Eigen::Vector3d::UnitY(), arcs,
                                              timed.shape.sensor_positions_mm, instrument.length_mm, settings.shape.step_mm);
    shapes.push_back(std::move(timed));
  }
  return shapes;
}

}  // namespace

std::vector<TimedShape> reconstructShapes(const InstrumentConfig& instrument,
                                          const std::map<int, std::vector<ImuSample>>& samples,
                                          const PoseTrack& base, const ShapePipelineSettings& settings,
                                          const std::function<void(double)>& progress) {
  validateInstrument(instrument);
  if (!(settings.every_s > 0.0)) throw std::invalid_argument("the shape interval must be positive");
  const Chain chain = chainInSensorOrder(instrument, samples);
  std::vector<TimedShape> shapes = settings.method == ShapeMethod::kPaper
                                       ? paperShapes(instrument, chain, base, settings)
                                       : orientationShapes(instrument, chain, base, settings, progress);
  if (progress) progress(1.0);
  return shapes;
}

}  // namespace flexnav
