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

// The base's travel along its own axis since `start`: how far the shaft has been pushed in.
double insertionDepth_mm(const Pose& start, const Pose& now) {
  return (now.position_mm - start.position_mm).dot(start.orientation * Eigen::Vector3d::UnitX());
}

class OrientationShapes {
 public:
  OrientationShapes(const InstrumentConfig& instrument, const Chain& chain, const PoseTrack& base,
                    const ShapePipelineSettings& settings)
      : instrument_(instrument), chain_(chain), base_(base), settings_(settings),
        reconstructor_(instrument, settings.method, settings.shape), orientation_(chain.size(), settings.orientation),
        corrections_(chain.size()), memory_(settings.memory), clock_(0.0, settings.every_s),
        remember_(settings.path_memory && settings.method == ShapeMethod::kSmooth) {}

  std::vector<TimedShape> run(const std::function<void(double)>& progress) {
    const std::vector<ImuSample>& times = *chain_.front();
    std::vector<const ImuSample*> row(chain_.size());
    for (size_t n = 0; n < times.size(); ++n) {
      for (size_t i = 0; i < chain_.size(); ++i) row[i] = &(*chain_[i])[n];
      orientation_.update(row, samplePeriod_s(times, n));
      const bool cradle_ends = n + 1 == times.size() || times[n + 1].t_s - times.front().t_s > settings_.cradle_s;
      if (!referenced_ && (settings_.cradle_s <= 0.0 || cradle_ends)) takeReference(times[n].t_s);
      if (referenced_) step(times[n].t_s);
      if (progress && n % 1000 == 0) progress(static_cast<double>(n) / times.size());
    }
    return std::move(shapes_);
  }

 private:
  void takeReference(double t_s) {
    start_base_ = baseAt(base_, instrument_, t_s);
    if (settings_.cradle_s > 0.0) {
      if (!orientation_.atRest())
        throw std::invalid_argument("the instrument did not rest in its cradle for the first " +
                                    std::to_string(settings_.cradle_s) + " s (a cradle time of 0 goes without it)");
      for (size_t i = 0; i < chain_.size(); ++i)
        corrections_[i] = cradleCorrection(orientation_.orientation(i), cradleSensorToWorld(start_base_, instrument_.sensors[i]));
    }
    referenced_ = true;
    clock_ = OutputClock(t_s, settings_.every_s);
  }

  void step(double t_s) {
    std::vector<Eigen::Quaterniond> sensor_to_world(chain_.size());
    for (size_t i = 0; i < chain_.size(); ++i) sensor_to_world[i] = corrections_[i].apply(orientation_.orientation(i));
    const Pose base = baseAt(base_, instrument_, t_s);
    const double depth = insertionDepth_mm(start_base_, base);
    if (remember_) memory_.observe(t_s, depth, arcs_, reconstructor_.tangents(sensor_to_world));
    if (!clock_.due(t_s)) return;
    const std::vector<WeightedTangent> more =
        remember_ ? memory_.along(t_s, depth, instrument_.length_mm) : std::vector<WeightedTangent>();
    shapes_.push_back({t_s, reconstructor_.reconstruct(base, sensor_to_world, more)});
  }

  const InstrumentConfig& instrument_;
  const Chain& chain_;
  const PoseTrack& base_;
  const ShapePipelineSettings& settings_;
  const std::vector<double> arcs_ = instrument_.sensorArcs_mm();
  ShapeReconstructor reconstructor_;
  ChainOrientation orientation_;
  std::vector<OrientationCorrection> corrections_;
  PathMemory memory_;
  OutputClock clock_;
  const bool remember_;
  bool referenced_ = false;
  Pose start_base_;
  std::vector<TimedShape> shapes_;
};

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
                                       : OrientationShapes(instrument, chain, base, settings).run(progress);
  if (progress) progress(1.0);
  return shapes;
}

}  // namespace flexnav
