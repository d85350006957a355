#include "core/orientation/chain_orientation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"
#include "core/orientation/orientation_smoother.h"

namespace flexnav {

namespace {

Eigen::Vector3d componentMedian(std::vector<Eigen::Vector3d> v) {
  Eigen::Vector3d m;
  for (int axis = 0; axis < 3; ++axis) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end(),
                     [axis](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a[axis] < b[axis]; });
    m[axis] = v[v.size() / 2][axis];
  }
  return m;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

ChainOrientation::ChainOrientation(size_t sensors, const ChainOrientationSettings& settings)
    : settings_(settings),
      filters_(sensors, Ahrs(settings.ahrs)),
      rejected_(sensors, false),
      world_field_(sensors, Eigen::Vector3d::Zero()),
      norm_uT_(sensors, 0.0),
      dip_deg_(sensors, 0.0),
      accounts_(sensors, FieldAccount(settings.ahrs)) {}

bool ChainOrientation::atRest() const {
  return std::all_of(filters_.begin(), filters_.end(), [](const Ahrs& f) { return f.atRest(); });
}

// The heading each sensor's field gives, against the chain's median (the horizontal part is what
// turns a heading: a magnet's field across it turns it by its share of that part).
std::vector<bool> ChainOrientation::disagreeingSensors() const {
  const size_t n = filters_.size();
  std::vector<bool> disagree(n, false);
  if (n < 3) return disagree;  // two sensors cannot tell which one is wrong
  std::vector<Eigen::Vector3d> level(n);
  for (size_t i = 0; i < n; ++i) level[i] = Eigen::Vector3d(world_field_[i].x(), world_field_[i].y(), 0.0).normalized();
  const Eigen::Vector3d chain = componentMedian(level).normalized();
  const double limit = std::cos(settings_.field_disagreement_deg * kDegToRad);
  for (size_t i = 0; i < n; ++i) disagree[i] = level[i].dot(chain) < limit;
  return disagree;
}

// Magnitude and dip need no heading: they are tested against the whole chain's, which the
// sensors that see the Earth's field alone, more than half of them, decide.
void ChainOrientation::averageFields(const std::vector<const ImuSample*>& samples, double period_s) {
  const double gain = started_ ? std::min(1.0, period_s / settings_.field_average_s) : 1.0;
  for (size_t i = 0; i < filters_.size(); ++i) {
    const Eigen::Vector3d world = filters_[i].orientation() * samples[i]->mag_uT;
    const double norm = world.norm();
    if (norm <= 0.0 || !std::isfinite(norm)) continue;
    world_field_[i] += gain * (world - world_field_[i]);
    const double dip = std::asin(std::clamp(-world.z() / norm, -1.0, 1.0)) * kRadToDeg;
    norm_uT_[i] += gain * (norm - norm_uT_[i]);
    dip_deg_[i] += gain * (dip - dip_deg_[i]);
  }
}

std::vector<bool> ChainOrientation::offChainField() const {
  std::vector<bool> off(filters_.size(), false);
  if (filters_.size() < 3) return off;
  const double norm = median(norm_uT_), dip = median(dip_deg_);
  for (size_t i = 0; i < off.size(); ++i)
    off[i] = std::abs(norm_uT_[i] - norm) > settings_.field_norm_tolerance_uT ||
             std::abs(dip_deg_[i] - dip) > settings_.field_dip_tolerance_deg;
  return off;
}

void ChainOrientation::takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups) {
  if (ups.size() != filters_.size()) throw std::invalid_argument("one series of ups per sensor is needed");
  ups_ = std::move(ups);
}

Eigen::Quaterniond ChainOrientation::orientation(size_t sensor) const {
  const Eigen::Quaterniond q = filters_[sensor].orientation();
  if (ups_.empty() || updates_ == 0 || updates_ > ups_[sensor].size()) return q;
  return withInclination(q, ups_[sensor][updates_ - 1]);
}

void ChainOrientation::update(const std::vector<const ImuSample*>& samples, double period_s) {
  if (started_) {
    rejected_ = disagreeingSensors();
    const std::vector<bool> off = offChainField();
    for (size_t i = 0; i < off.size(); ++i) rejected_[i] = rejected_[i] || off[i];
  }
  for (size_t i = 0; i < filters_.size(); ++i) {
    const ImuSample& s = *samples[i];
    filters_[i].update(s.gyro_radps, s.accel_mps2, s.mag_uT, period_s, !rejected_[i]);
    accounts_[i].add(filters_[i], s.gyro_radps, s.mag_uT, rejected_[i], period_s);
  }
  averageFields(samples, period_s);  // as the orientations now turn them
  started_ = true;
  ++updates_;
}

}  // namespace flexnav
