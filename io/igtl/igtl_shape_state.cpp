#include "io/igtl/igtl_shape_state.h"

#include <string>
#include <utility>

#include "core/shape/centreline_poses.h"
#include "core/shape/shape_trust_report.h"

namespace flexnav {

namespace {

// A shape not to be trusted is still sent (a client may show it, marked); its STATUS says so.
void appendShapeQuality(IgtlBytes& out, const ShapeQuality& quality, std::uint64_t unix_us) {
  appendStatus(out, "ShapeQuality", quality.trusted ? IgtlStatusCode::kOk : IgtlStatusCode::kError, describeQuality(quality),
               unix_us, quality.doubts);
}

}  // namespace

IgtlState igtlStateOfShape(const InstrumentShape& shape, const ShapeQuality& quality, const std::vector<double>& sensor_arcs_mm,
                           std::uint64_t unix_us, std::chrono::steady_clock::time_point received,
                           bool with_tdata) {
  IgtlState state;
  state.received = received;
  state.unix_us = unix_us;
  const std::vector<Eigen::Matrix4d> poses = sensorPoses(shape, sensor_arcs_mm);
  std::vector<std::pair<std::string, Eigen::Matrix4d>> elements;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    appendTransform(state.stream, sensorTransformName(i), poses[i], unix_us);
    elements.emplace_back(sensorTransformName(i), poses[i]);
  }
  appendTransform(state.stream, "BaseToTracker", basePose(shape), unix_us);
  appendCentreline(state.stream, "Centreline", shape.centreline, unix_us);
  appendShapeQuality(state.stream, quality, unix_us);
  if (with_tdata) appendTrackingData(state.tdata, "FlexNav", elements, unix_us);
  return state;
}

}  // namespace flexnav
