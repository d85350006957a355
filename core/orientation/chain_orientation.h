#pragma once
// Every sensor's AHRS of a chain, run together so that the chain can check each magnetometer
// against its neighbours: in a uniform field every sensor, turned to the world by its own
// orientation, sees the same field direction. A sensor whose field points elsewhere than the
// median of the sensors around it (a magnet or steel near that part of the shaft) gets no
// heading correction from its magnetometer; its heading is carried by its gyro until the field
// agrees again.
#include <vector>

#include "core/common/samples.h"
#include "core/orientation/ahrs.h"
#include "core/orientation/field_account.h"

namespace flexnav {

struct ChainOrientationSettings {
  AhrsSettings ahrs;
  double field_disagreement_deg = 5.0;  // above this the sensor's field is not used for heading
  int neighbours = 4;                   // on each side, for the median field
};

class ChainOrientation {
 public:
  ChainOrientation(size_t sensors, const ChainOrientationSettings& settings = {});

  /// One sample per sensor, all taken at the same instant, `period_s` after the previous ones.
  void update(const std::vector<const ImuSample*>& samples, double period_s);

  Eigen::Quaterniond orientation(size_t sensor) const { return filters_[sensor].orientation(); }
  bool atRest() const;  // every sensor
  bool fieldRejected(size_t sensor) const { return rejected_[sensor]; }
  /// The sensor's heading goes without its field now: rejected by the chain or disturbed for its own AHRS.
  bool fieldUnused(size_t sensor) const { return rejected_[sensor] || filters_[sensor].magneticDisturbance(); }
  /// What each sensor's field did for its heading so far (field_account.h), instrument order.
  const std::vector<FieldAccount>& fieldAccounts() const { return accounts_; }

 private:
  std::vector<bool> disagreeingSensors(const std::vector<const ImuSample*>& samples) const;

  ChainOrientationSettings settings_;
  std::vector<Ahrs> filters_;
  std::vector<bool> rejected_;
  std::vector<FieldAccount> accounts_;
  bool started_ = false;
};

}  // namespace flexnav
