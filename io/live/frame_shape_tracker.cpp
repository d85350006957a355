#include "io/live/frame_shape_tracker.h"

#include <stdexcept>
#include <string>

namespace flexnav {

namespace {

ShapePipelineSettings trackerSettings(const ChainShapeSetup& setup) {
  ShapePipelineSettings settings = setup.settings;
  settings.samples_calibrated = changesSamples(setup.calibration);
  return settings;
}

}  // namespace

FrameShapeTracker::FrameShapeTracker(const ChainShapeSetup& setup)
    : setup_(setup), tracker_(setup.instrument, trackerSettings(setup)), row_(setup.instrument.sensors.size()) {
  if (setup.settings.look_ahead_s > 0.0) ahead_.emplace(setup.instrument, trackerSettings(setup));
}

const std::vector<ImuSample>& FrameShapeTracker::calibratedRow(const DecodedFrame& frame, double t_s) {
  if (frame.sensors.size() != row_.size())
    throw std::runtime_error("the device sends " + std::to_string(frame.sensors.size()) + " sensors, the instrument " +
                             setup_.instrument.name + " has " + std::to_string(row_.size()));
  for (std::size_t i = 0; i < row_.size(); ++i) {
    const int id = setup_.instrument.sensors[i].id;
    row_[i] = physicalSample(frame.sensors[i], setup_.raw_scale, t_s, id);
    if (!setup_.calibration.empty()) row_[i] = setup_.calibration.at(id).apply(row_[i]);
  }
  return row_;
}

std::optional<double> FrameShapeTracker::advanceClock(const DecodedFrame& frame, std::uint64_t received_unix_us,
                                                      bool new_segment) {
  const double t_s = clock_.seconds(frame, received_unix_us, new_segment);
  if (started_ && !new_segment && t_s <= last_t_s_) return std::nullopt;  // late: the orientations are past it
  // The AHRS needs a positive period even for its first sample: there, the last one seen, or
  // before any, the usual 200 Hz (its gains barely depend on it).
  if (started_ && !new_segment) last_period_s_ = t_s - last_t_s_;
  started_ = true;
  last_t_s_ = t_s;
  return t_s;
}

std::vector<TimedShape> FrameShapeTracker::pushRecorded(const DecodedFrame& frame, std::uint64_t received_unix_us,
                                                        bool new_segment, bool last, const std::optional<Pose>& base) {
  std::vector<TimedShape> shapes;
  if (!ahead_) {
    if (auto shape = push(frame, received_unix_us, new_segment, last, true, base)) shapes.push_back(std::move(*shape));
    return shapes;
  }
  const std::optional<double> t_s = advanceClock(frame, received_unix_us, new_segment);
  if (!t_s) return shapes;
  try {
    return ahead_->push(calibratedRow(frame, *t_s), base.value_or(setup_.instrument.base), last_period_s_, last);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

std::optional<std::vector<ImuSample>> FrameShapeTracker::takeRow(const DecodedFrame& frame, std::uint64_t received_unix_us,
                                                                 bool new_segment) {
  const std::optional<double> t_s = advanceClock(frame, received_unix_us, new_segment);
  if (!t_s) return std::nullopt;
  return calibratedRow(frame, *t_s);
}

void FrameShapeTracker::takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups) {
  if (ahead_) ahead_->takeUpsFrom(std::move(ups));
}

std::optional<TimedShape> FrameShapeTracker::push(const DecodedFrame& frame, std::uint64_t received_unix_us,
                                                  bool new_segment, bool last, bool wanted,
                                                  const std::optional<Pose>& base) {
  const std::optional<double> t_s = advanceClock(frame, received_unix_us, new_segment);
  if (!t_s) return std::nullopt;
  try {
    return tracker_.push(calibratedRow(frame, *t_s), base.value_or(setup_.instrument.base), last_period_s_, last, wanted);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace flexnav
