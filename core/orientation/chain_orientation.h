#pragma once
// Every sensor's AHRS of a chain, run together so that the chain can check each magnetometer
// against the others: the Earth's field is the same over the instrument's length, so every
// sensor sees the same magnitude and dip, and, turned to the world by its own orientation, the
// same direction. A sensor whose field differs from the chain's (a magnet or steel near that part
// of the shaft) gets no heading correction from its magnetometer; its heading is carried by its
// gyro until the field agrees again. A sensor's own AHRS would take a field that stays changed
// for long as the new normal; the chain does not, while the other sensors still see the old one.
#include <vector>

#include "core/common/samples.h"
#include "core/orientation/ahrs.h"
#include "core/orientation/field_account.h"

namespace flexnav {

struct ChainOrientationSettings {
  AhrsSettings ahrs;
  // The heading a sensor's field gives against the chain's median (the whole chain's: a magnet
  // turns the field of several neighbours alike, so they would outvote the sensors away from it).
  // Two calibrated sensors' headings differ by about 1.5 deg in a clean field (an inclination error
  // of 0.5 deg turns a heading by tan(dip) times it, 1 deg at a dip of 65 deg, each); above this
  // the field is not used for heading. 2 deg rejects more of a magnet, and honest sensors too.
  double field_disagreement_deg = 3.0;
  // The magnitude and dip tests see each sensor's field averaged this long: a magnetometer's noise
  // (0.7 uT a sample, BROAD's) falls to about 0.1 uT, and a magnet's onset is seen within it.
  double field_average_s = 0.25;
  // From the chain's median. Calibrated sensors read the Earth's field within about 1 % (0.5 uT)
  // of each other and its dip within their inclination error (0.5 deg): four times that. A magnet
  // moves magnitude, dip and heading together, and 2 uT across the field's horizontal part (21 uT
  // at a dip of 65 deg) is a heading 5 deg off.
  double field_norm_tolerance_uT = 2.0;
  double field_dip_tolerance_deg = 2.0;
};

class ChainOrientation {
 public:
  ChainOrientation(size_t sensors, const ChainOrientationSettings& settings = {});

  /// One sample per sensor, all taken at the same instant, `period_s` after the previous ones.
  void update(const std::vector<const ImuSample*>& samples, double period_s);

  /// A replay's inclination without the low-pass's lag (orientation_smoother.h): ups[sensor][k],
  /// each sensor's up in its own frame at its k-th sample, tilts what orientation() gives at the
  /// k-th update (the heading stays the chain's). Give it before the first update.
  void takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups);

  Eigen::Quaterniond orientation(size_t sensor) const;
  bool atRest() const;  // every sensor
  bool fieldRejected(size_t sensor) const { return rejected_[sensor]; }
  /// The sensor's heading goes without its field now: rejected by the chain or disturbed for its own AHRS.
  bool fieldUnused(size_t sensor) const { return rejected_[sensor] || filters_[sensor].magneticDisturbance(); }
  /// What each sensor's field did for its heading so far (field_account.h), instrument order.
  const std::vector<FieldAccount>& fieldAccounts() const { return accounts_; }

 private:
  std::vector<bool> disagreeingSensors() const;
  void averageFields(const std::vector<const ImuSample*>& samples, double period_s);
  std::vector<bool> offChainField() const;

  ChainOrientationSettings settings_;
  std::vector<Ahrs> filters_;
  std::vector<bool> rejected_;
  // Each sensor's field turned to the world, its magnitude and dip, averaged over field_average_s.
  std::vector<Eigen::Vector3d> world_field_;
  std::vector<double> norm_uT_, dip_deg_;
  std::vector<FieldAccount> accounts_;
  std::vector<std::vector<Eigen::Vector3d>> ups_;  // takeUpsFrom's; empty: none
  size_t updates_ = 0;
  bool started_ = false;
};

}  // namespace flexnav
