#include "core/shape/shape_tracker.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace flexnav {

namespace {

constexpr double kMinimumCradle_s = 1.0;  // the still start the reference needs at least
constexpr double kLoopCheckEvery_s = 0.1;
constexpr double kLagWindow_s = 2.0;
constexpr double kLagMoving_mm = 2.0;  // the tip lag's change over kLagWindow_s that says the loop grows or relaxes

std::string formatSeconds(double s, const char* format = "%.2f") {
  char text[32];
  std::snprintf(text, sizeof text, format, s);
  return text;
}

// Why the cradle reference cannot be taken after `cradle_s` of samples the sensors did not read as at rest.
std::string notRestedReason(double cradle_s, bool samples_calibrated) {
  const std::string first = "the instrument did not rest in its cradle for the first " + formatSeconds(cradle_s, "%g") + " s";
  if (!samples_calibrated)
    return first + " as its uncalibrated sensors read it: no chain calibration was given (or one that changes "
                   "nothing); give the one from `flexnav calibrate --chain` (a cradle time of 0 goes without the cradle)";
  return first + ": its sensors read motion there (a cradle time of 0 goes without it)";
}

}  // namespace

Eigen::Quaterniond cradleSensorToWorld(const Pose& base, const SensorMount& sensor) {
  return (base.orientation * sensor.sensor_to_segment).normalized();
}

double insertionDepth_mm(const Pose& start, const Pose& now) {
  return (now.position_mm - start.position_mm).dot(start.orientation * Eigen::Vector3d::UnitX());
}

ShapeTracker::ShapeTracker(const InstrumentConfig& instrument, const ShapePipelineSettings& settings)
    : instrument_(instrument), settings_(settings), arcs_mm_(instrument.sensorArcs_mm()),
      reconstructor_(instrument, settings.method, settings.shape),
      orientation_(instrument.sensors.size(), settings.orientation), corrections_(instrument.sensors.size()),
      memory_(settings.memory), slip_(settings.slip),
      health_(instrument.sensors.size(), settings.health), remember_(remembersPath(settings)) {
  if (!(settings.every_s >= 0.0)) throw std::invalid_argument("the shape interval must not be negative");
}

void ShapeTracker::takeReference(const Pose& base, bool left_cradle) {
  start_base_ = base;
  health_.startFrom(!cradle_dropped_, settings_.cradle_s > 0.0);
  if (settings_.cradle_s > 0.0) {
    if (!left_cradle && !orientation_.atRest())
      throw std::invalid_argument(notRestedReason(settings_.cradle_s, settings_.samples_calibrated));
    std::vector<Eigen::Quaterniond> measured, expected;
    for (size_t i = 0; i < corrections_.size(); ++i) {
      measured.push_back(orientation_.orientation(i));
      expected.push_back(cradleSensorToWorld(base, instrument_.sensors[i]));
    }
    // The base's frame (an optical tracker's, say) need not have z up: its up is found here.
    const Eigen::Vector3d up = cradleUp(measured, expected);
    for (size_t i = 0; i < corrections_.size(); ++i) corrections_[i] = cradleCorrection(measured[i], expected[i], up);
  }
  referenced_ = true;
}

bool OutputSchedule::due(double t_s) {
  if (every_s_ <= 0.0) return true;
  if (t_s < next_s_ - 1e-9) return false;
  next_s_ += every_s_ * std::ceil((t_s - next_s_ + 1e-9) / every_s_);
  return true;
}

std::optional<ShapeInstant> ShapeTracker::advance(const std::vector<ImuSample>& samples, const Pose& base,
                                                  double period_s, bool last) {
  if (samples.size() != arcs_mm_.size()) throw std::invalid_argument("one sample per sensor is needed");
  if (!(period_s > 0.0)) throw std::invalid_argument("the time between samples must be positive");
  std::vector<const ImuSample*> row;
  for (const ImuSample& s : samples) row.push_back(&s);
  orientation_.update(row, period_s);
  checkHealth(row, period_s);
  const double t = samples.front().t_s;
  if (!started_) start_s_ = t;
  started_ = true;
  // The instrument may leave its cradle before the cradle time: the reference is taken then.
  const bool left_cradle = !referenced_ && settings_.cradle_s > 0.0 && cradle_start_.moved(row, t);
  if (left_cradle && t - start_s_ < kMinimumCradle_s && settings_.cradle_if_rested) {
    settings_.cradle_s = 0.0;  // moving from the start: no cradle reference
    cradle_dropped_ = true;
  } else if (left_cradle && t - start_s_ < kMinimumCradle_s)
    throw std::invalid_argument("the instrument rested only " + formatSeconds(t - start_s_) +
                                " s in its cradle before moving (at least 1 s is needed; a cradle time of 0 goes without it)");
  if (!referenced_ && (settings_.cradle_s <= 0.0 || last || left_cradle || t - start_s_ >= settings_.cradle_s - 1e-9)) {
    takeReference(base, left_cradle);
    schedule_ = OutputSchedule(t, settings_.every_s);
  }
  if (!referenced_) return std::nullopt;

  ShapeInstant instant{t, base, insertionDepth_mm(start_base_, base), std::vector<Eigen::Quaterniond>(corrections_.size()), {}, {}, {}, 0u, 0.0, 0.0};
  for (size_t i = 0; i < corrections_.size(); ++i)
    instant.sensor_to_world[i] = corrections_[i].apply(orientation_.orientation(i));
  instant.tangents = reconstructor_.tangents(instant.sensor_to_world);
  instant.tangent_sigmas_rad = health_.sensorSigmas_rad(settings_.shape.tangent_sigma_rad);
  instant.doubts = health_.doubts();
  if (remember_ && settings_.track_slip) followSlip(instant);
  if (loopMoving(instant)) instant.doubts |= kDoubtLoopForming;
  if (remember_) memory_.observe(t, instant.depth_mm, arcs_mm_, instant.tangents);
  return instant;
}

void ShapeTracker::checkHealth(const std::vector<const ImuSample*>& row, double period_s) {
  std::vector<Eigen::Quaterniond> sensor_to_enu(row.size());
  std::vector<bool> rejected(row.size());
  for (size_t i = 0; i < row.size(); ++i) {
    sensor_to_enu[i] = orientation_.orientation(i);
    rejected[i] = orientation_.fieldUnused(i);
  }
  health_.update(row, sensor_to_enu, rejected, period_s);
}

// The detector's times are seconds: fed ten times a second, it costs the live path nothing.
bool ShapeTracker::loopMoving(ShapeInstant& instant) {
  if (settings_.look_ahead_s > 0.0 || instant.slips_mm.empty()) return false;  // a replay's look-ahead sees the loop
  if (instant.t_s >= loops_next_s_) {
    loops_next_s_ = instant.t_s + kLoopCheckEvery_s;
    const std::optional<FormingLoop> loop = loops_.update(instant.t_s, instant.depth_mm, arcs_mm_, instant.slips_mm);
    if (!loop) lags_.clear();
    if (loop) lags_.emplace_back(instant.t_s, loop->tip_lag_mm);
    while (!lags_.empty() && lags_.front().first < instant.t_s - kLagWindow_s) lags_.pop_front();
    const bool moving = loop && std::abs(lags_.back().second - lags_.front().second) > kLagMoving_mm;
    moving_loop_ = moving ? loop : std::nullopt;
  }
  if (!moving_loop_) return false;
  instant.lumen_moved_mm = moving_loop_->tip_lag_mm;
  instant.lumen_moved_from_mm = moving_loop_->arc_from_mm;
  return true;
}

void ShapeTracker::followSlip(ShapeInstant& instant) {
  instant.slips_mm = slip_.update(atlas_, instant.depth_mm, arcs_mm_, instant.tangents);
  std::vector<double> places(arcs_mm_.size());
  for (size_t i = 0; i < places.size(); ++i) places[i] = arcs_mm_[i] + instant.depth_mm - instant.slips_mm[i];
  atlas_.observe(instant.t_s, places, instant.tangents);
}

std::vector<WeightedTangent> ShapeTracker::remembered(const ShapeInstant& instant) const {
  if (!remember_) return {};
  return memory_.along(instant.t_s, instant.depth_mm, instrument_.length_mm, arcs_mm_);
}

TimedShape ShapeTracker::shapeAt(const ShapeInstant& instant, const std::vector<WeightedTangent>& more) const {
  TimedShape shape{instant.t_s, reconstructor_.reconstruct(instant.base, instant.sensor_to_world, more), instant.depth_mm,
                   instant.slips_mm, {}};
  std::vector<double> arcs;
  for (const CentrelineSample& p : shape.shape.centreline) arcs.push_back(p.arc_mm);
  std::vector<double> sigma_mm =
      shapeUncertainty_mm(arcs_mm_, arcs, instant.tangent_sigmas_rad, settings_.shape.base_sigma_mm);
  for (size_t j = 0; j < sigma_mm.size(); ++j)
    if (arcs[j] >= instant.lumen_moved_from_mm) sigma_mm[j] = std::hypot(sigma_mm[j], instant.lumen_moved_mm);
  for (size_t j = 0; j < sigma_mm.size(); ++j) shape.shape.centreline[j].uncertainty_mm = sigma_mm[j];
  shape.quality = assessShape(health_.settings(), instant.doubts, sigma_mm.empty() ? 0.0 : sigma_mm.back());
  return shape;
}

std::optional<TimedShape> ShapeTracker::push(const std::vector<ImuSample>& samples, const Pose& base, double period_s,
                                             bool last, bool wanted) {
  const std::optional<ShapeInstant> instant = advance(samples, base, period_s, last);
  if (!instant || !wanted || !due(instant->t_s)) return std::nullopt;
  return shapeAt(*instant, remembered(*instant));
}

}  // namespace flexnav
