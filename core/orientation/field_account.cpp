#include "core/orientation/field_account.h"

#include <algorithm>

#include "core/common/units.h"

namespace flexnav {

FieldAccount::FieldAccount(const AhrsSettings& settings)
    : turning_radps_(settings.bias.max_bias_radps), telling_turn_rad_(settings.field_rotation.min_turn_deg * kDegToRad) {}

void FieldAccount::add(const Ahrs& ahrs, const Eigen::Vector3d& gyro_radps, const Eigen::Vector3d& mag_uT,
                       bool withheld, double period_s) {
  followRepeats(gyro_radps - ahrs.gyroBias(), mag_uT, period_s);
  FieldUse use = withheld ? withheldUse(mag_uT) : ahrs.fieldUse();
  const bool saturated = (held_ && mag_uT.array().abs() > kStrongestEarthField_uT).any();
  // A dead one looks disturbed too, or as if it followed the sensor; a reading of no field stays none.
  if (!givesHeading(use) && use != FieldUse::kNone && held_.all()) use = FieldUse::kDead;
  if (!givesHeading(use) && saturated) use = FieldUse::kSaturated;
  if (use == FieldUse::kWorldOffset) offset_uT_ = ahrs.fieldOffset();
  seconds_[static_cast<int>(use)] += period_s;
  total_s_ += period_s;
}

// What the AHRS would have made of a reading the chain withheld.
FieldUse FieldAccount::withheldUse(const Eigen::Vector3d& mag_uT) const {
  const bool none = !mag_uT.allFinite() || mag_uT.norm() < kWeakestEarthField_uT;
  return none ? FieldUse::kNone : FieldUse::kDisagrees;
}

// As the AHRS tells a dead magnetometer (Ahrs::liveField), axis by axis, or a reading that
// repeated through a turn that changes a live field by far more than its noise (the AHRS asks
// more: a turn faster than any bias, which an instrument pushed in slowly may never make); once
// held, an axis stays held while its reading repeats.
void FieldAccount::followRepeats(const Eigen::Vector3d& turn_rate, const Eigen::Vector3d& mag_uT, double period_s) {
  if (!mag_uT.allFinite()) return;
  const Eigen::Array<bool, 3, 1> same = mag_uT.array() == last_;
  const double turn = turn_rate.norm() * period_s;
  same_s_ = same.select(same_s_ + period_s, 0.0);
  same_turn_ = same.select(same_turn_ + turn, 0.0);
  last_ = mag_uT.array();
  const Eigen::Array<bool, 3, 1> turned = same_turn_ > turning_radps_ * same_s_ || same_turn_ > telling_turn_rad_;
  held_ = same && (held_ || (same_s_ >= kStuckField_s && turned));
}

double FieldAccount::withoutHeading_s() const {
  return total_s_ - seconds(FieldUse::kWorld) - seconds(FieldUse::kWorldOffset);
}

double FieldAccount::share(FieldUse use) const { return total_s_ > 0.0 ? seconds(use) / total_s_ : 0.0; }

double FieldAccount::withoutHeadingShare() const { return total_s_ > 0.0 ? withoutHeading_s() / total_s_ : 0.0; }

FieldUse FieldAccount::mainFault() const {
  FieldUse worst = FieldUse::kWorld;
  double most = 0.0;
  for (int i = 0; i < kFieldUses; ++i) {
    const FieldUse use = static_cast<FieldUse>(i);
    if (!givesHeading(use) && seconds(use) > most) {
      worst = use;
      most = seconds(use);
    }
  }
  return worst;
}

}  // namespace flexnav
