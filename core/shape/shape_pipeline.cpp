#include "core/shape/shape_pipeline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/common/memory_bound.h"
#include "core/orientation/orientation_smoother.h"
#include "core/orientation/trajectory.h"
#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_paper.h"
#include "core/shape/shape_tracker.h"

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
  for (size_t n = 1; n < first.size(); ++n)
    if (!(first[n].t_s > first[n - 1].t_s))
      throw std::invalid_argument("sample times must increase (t = " + std::to_string(first[n].t_s) + " s follows " +
                                  std::to_string(first[n - 1].t_s) + " s)");
  for (size_t i = 1; i < chain.size(); ++i) {
    bool same = chain[i]->size() == first.size();
    for (size_t n = 0; same && n < first.size(); ++n) same = std::abs((*chain[i])[n].t_s - first[n].t_s) < 1e-6;
    if (!same)
      throw std::invalid_argument("sensor " + std::to_string(instrument.sensors[i].id) +
                                  "'s sample times differ from sensor " + std::to_string(instrument.sensors[0].id) + "'s");
  }
  return chain;
}

// Each sensor's whole series through the replay smoother: its inclination at every sample.
std::vector<std::vector<Eigen::Vector3d>> smoothedChainUps(const Chain& chain, const AhrsSettings& settings) {
  std::vector<std::vector<Eigen::Vector3d>> ups;
  for (const std::vector<ImuSample>* series : chain) ups.push_back(smoothedUps(*series, settings));
  return ups;
}

Pose baseAt(const PoseTrack& base, const InstrumentConfig& instrument, double t_s) {
  return base.empty() ? instrument.base : base.at(t_s);
}

// Either tracker, one instant at a time: `Push` adds that instant's shapes (if any) to `shapes`.
template <typename Tracker, typename Push>
ShapeRun trackShapes(Tracker& tracker, Push push, const InstrumentConfig& instrument, const Chain& chain,
                     const PoseTrack& base, const std::function<void(double)>& progress) {
  const std::vector<ImuSample>& times = *chain.front();
  std::vector<ImuSample> row(chain.size());
  ShapeRun run;
  for (size_t n = 0; n < times.size(); ++n) {
    for (size_t i = 0; i < chain.size(); ++i) row[i] = (*chain[i])[n];
    push(tracker, row, baseAt(base, instrument, times[n].t_s), samplePeriod_s(times, n), n + 1 == times.size(), run.shapes);
    // Often: a shape can take milliseconds, and a stop is noticed here (ui/common/progress.h).
    if (progress && n % 10 == 0) progress(static_cast<double>(n) / times.size());
  }
  run.field = tracker.orientation().fieldAccounts();
  return run;
}

ShapeRun trackShapes(const InstrumentConfig& instrument, const Chain& chain, const PoseTrack& base,
                     const ShapePipelineSettings& settings, const std::function<void(double)>& progress) {
  if (settings.look_ahead_s > 0.0) {
    LookAheadTracker tracker(instrument, settings);
    if (settings.smooth_inclination) tracker.takeUpsFrom(smoothedChainUps(chain, settings.orientation.ahrs));
    auto push = [](LookAheadTracker& t, const std::vector<ImuSample>& row, const Pose& b, double period, bool last,
                   std::vector<TimedShape>& shapes) {
      for (TimedShape& shape : t.push(row, b, period, last)) shapes.push_back(std::move(shape));
    };
    return trackShapes(tracker, push, instrument, chain, base, progress);
  }
  ShapeTracker tracker(instrument, settings);
  auto push = [](ShapeTracker& t, const std::vector<ImuSample>& row, const Pose& b, double period, bool last,
                 std::vector<TimedShape>& shapes) {
    if (auto shape = t.push(row, b, period, last)) shapes.push_back(std::move(*shape));
  };
  return trackShapes(tracker, push, instrument, chain, base, progress);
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
  OutputSchedule schedule(times.front().t_s, settings.every_s);
  for (size_t n = 0; n < times.size(); ++n) {
    if (!schedule.due(times[n].t_s)) continue;
    TimedShape timed{times[n].t_s, {}, 0.0, {}, unassessedQuality()};
    for (size_t i = 0; i < chain.size(); ++i)
      timed.shape.sensor_positions_mm.push_back(start_mm[i] + start_orientation[i] * trajectories[i][n].position_mm);
    const Pose b = baseAt(base, instrument, timed.t_s);
    timed.depth_mm = insertionDepth_mm(start_base, b);
    timed.shape.centreline = splineCentreline(b.position_mm, b.orientation * Eigen::Vector3d::UnitY(), arcs,
                                              timed.shape.sensor_positions_mm, instrument.length_mm, settings.shape.step_mm);
    for (CentrelineSample& p : timed.shape.centreline) p.uncertainty_mm = std::nan("");  // drift: unbounded
    shapes.push_back(std::move(timed));
  }
  return shapes;
}

// All the shapes of a run are kept (to write, render or compare them): one a sample at most.
void checkShapesBound(const InstrumentConfig& instrument, const Chain& chain, const ShapePipelineSettings& settings) {
  const std::vector<ImuSample>& times = *chain.front();
  const double span_s = times.back().t_s - times.front().t_s;
  const double shapes = std::min(static_cast<double>(times.size()), std::floor(span_s / settings.every_s) + 1.0);
  std::ostringstream what;
  what.precision(4);
  what << "keeping " << shapes << " shapes (" << span_s << " s every " << 1000.0 * settings.every_s << " ms)";
  checkMemoryBound(what.str(), shapes * shapeBytes(instrument, settings.shape));
}

}  // namespace

std::vector<TimedShape> reconstructShapes(const InstrumentConfig& instrument,
                                          const std::map<int, std::vector<ImuSample>>& samples,
                                          const PoseTrack& base, const ShapePipelineSettings& settings,
                                          const std::function<void(double)>& progress) {
  return runShapes(instrument, samples, base, settings, progress).shapes;
}

ShapeRun runShapes(const InstrumentConfig& instrument, const std::map<int, std::vector<ImuSample>>& samples,
                   const PoseTrack& base, const ShapePipelineSettings& settings,
                   const std::function<void(double)>& progress) {
  validateInstrument(instrument);
  if (!(settings.every_s > 0.0)) throw std::invalid_argument("the shape interval must be positive");
  const Chain chain = chainInSensorOrder(instrument, samples);
  if (!base.empty() && (base.lastTime_s() < chain.front()->front().t_s || base.firstTime_s() > chain.front()->back().t_s))
    throw std::invalid_argument("the base poses' times do not overlap the samples' (another clock?)");
  checkShapeBound(instrument, settings.shape);
  checkShapesBound(instrument, chain, settings);
  ShapeRun run = settings.method == ShapeMethod::kPaper ? ShapeRun{paperShapes(instrument, chain, base, settings), {}}
                                                        : trackShapes(instrument, chain, base, settings, progress);
  if (progress) progress(1.0);
  return run;
}

}  // namespace flexnav
