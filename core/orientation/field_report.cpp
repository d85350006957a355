#include "core/orientation/field_report.h"

#include <cmath>

namespace flexnav {

namespace {

const char* whatItReads(FieldUse use) {
  switch (use) {
    case FieldUse::kFollowsSensor: return "reads a field that turns with the sensor, not with the world (a magnet on it or close to it?)";
    case FieldUse::kDisturbed: return "reads a field of another strength or dip than before (a magnet or steel nearby?)";
    case FieldUse::kDisagrees: return "reads a field unlike the rest of the chain's (a magnet or steel near it, or the sensor's own heading off?)";
    case FieldUse::kNone: return "reads no field (under 10 uT: switched off or not connected?)";
    case FieldUse::kDead: return "repeats one reading while the sensor turns (dead?)";
    case FieldUse::kSaturated: return "holds an axis at one reading stronger than any Earth field (at its range's end: a strong magnet?)";
    default: return "";
  }
}

}  // namespace

const char* fieldUseName(FieldUse use) {
  switch (use) {
    case FieldUse::kWorld: return "world";
    case FieldUse::kWorldOffset: return "world_offset";
    case FieldUse::kFollowsSensor: return "follows_sensor";
    case FieldUse::kDisturbed: return "disturbed";
    case FieldUse::kDisagrees: return "disagrees";
    case FieldUse::kNone: return "none";
    case FieldUse::kDead: return "dead";
    case FieldUse::kSaturated: return "saturated";
  }
  return "";
}

std::string fieldVerdict(const FieldAccount& account) {
  const double without = account.withoutHeadingShare(), offset = account.share(FieldUse::kWorldOffset);
  if (without < kNotableShare && offset < kNotableShare) return "ok";
  return without > offset ? fieldUseName(account.mainFault()) : "offset_found";
}

std::string fieldWarning(const std::string& who, const FieldAccount& account) {
  if (account.withoutHeadingShare() < kNotableShare) return "";
  const double percent = std::round(100.0 * account.withoutHeadingShare());
  return "warning: " + (who.empty() ? "" : who + ": ") + "magnetometer " + whatItReads(account.mainFault()) +
         ": heading from gyro and accelerometer only for " + std::to_string(static_cast<int>(percent)) + " % of the run\n";
}

std::string chainFieldWarnings(const std::vector<int>& ids, const std::vector<FieldAccount>& accounts) {
  std::string text;
  for (size_t i = 0; i < accounts.size() && i < ids.size(); ++i) text += fieldWarning("sensor " + std::to_string(ids[i]), accounts[i]);
  return text;
}

}  // namespace flexnav
