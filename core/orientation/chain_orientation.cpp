#include "core/orientation/chain_orientation.h"

#include <algorithm>
#include <cmath>

#include "core/common/units.h"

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

}  // namespace

ChainOrientation::ChainOrientation(size_t sensors, const ChainOrientationSettings& settings)
    : settings_(settings), filters_(sensors, Ahrs(settings.ahrs)), rejected_(sensors, false),
      accounts_(sensors, FieldAccount(settings.ahrs)) {}

bool ChainOrientation::atRest() const {
  return std::all_of(filters_.begin(), filters_.end(), [](const Ahrs& f) { return f.atRest(); });
}

std::vector<bool> ChainOrientation::disagreeingSensors(const std::vector<const ImuSample*>& samples) const {
  const size_t n = filters_.size();
  std::vector<Eigen::Vector3d> field(n);
  for (size_t i = 0; i < n; ++i) field[i] = (filters_[i].orientation() * samples[i]->mag_uT).normalized();
  std::vector<bool> disagree(n, false);
  if (n < 3) return disagree;  // two sensors cannot tell which one is wrong
  const double limit = std::cos(settings_.field_disagreement_deg * kDegToRad);
  for (size_t i = 0; i < n; ++i) {
    const size_t from = i > static_cast<size_t>(settings_.neighbours) ? i - settings_.neighbours : 0;
    const size_t to = std::min(n, i + settings_.neighbours + 1);
    const std::vector<Eigen::Vector3d> around(field.begin() + from, field.begin() + to);
    disagree[i] = field[i].dot(componentMedian(around).normalized()) < limit;
  }
  return disagree;
}

void ChainOrientation::update(const std::vector<const ImuSample*>& samples, double period_s) {
  if (started_) rejected_ = disagreeingSensors(samples);
  for (size_t i = 0; i < filters_.size(); ++i) {
    const ImuSample& s = *samples[i];
    // A zero field tells the AHRS to go on without its magnetometer this once.
    const Eigen::Vector3d mag = rejected_[i] ? Eigen::Vector3d::Zero() : s.mag_uT;
    filters_[i].update(s.gyro_radps, s.accel_mps2, mag, period_s);
    accounts_[i].add(filters_[i], s.gyro_radps, s.mag_uT, rejected_[i], period_s);
  }
  started_ = true;
}

}  // namespace flexnav
