#pragma once
// What a user is told about each sensor's magnetometer (core/orientation/field_account.h): one
// word for a summary, and a warning line when the heading came from the gyro and accelerometer
// alone for a notable share of the run.
#include <string>
#include <vector>

#include "core/orientation/field_account.h"

namespace flexnav {

// A healthy sensor's field is set aside for moments (a turn the field's delay shows as a
// disturbance, a neighbour passing steel); a tenth of the run is more than these.
constexpr double kNotableShare = 0.1;

/// The summary's name of a use: "world", "world_offset", "follows_sensor", "disturbed",
/// "disagrees", "none", "dead", "saturated".
const char* fieldUseName(FieldUse use);

/// "ok" when the field gave the heading as it was for all but a small share of the run; else
/// what took more of it: "offset_found" (the heading came from the field less a hard-iron offset
/// found on the sensor), or no heading from the field, named by the use that took most of that
/// time ("follows_sensor", ...).
std::string fieldVerdict(const FieldAccount& account);

/// "warning: sensor 3: magnetometer reads a field that turns with the sensor, not with the world
/// (a magnet on it or close to it?): heading from gyro and accelerometer only for 62 % of the
/// run\n", or "" when the field gave the heading for all but a small share. `who` names the
/// sensor ("" for the only one).
std::string fieldWarning(const std::string& who, const FieldAccount& account);

/// fieldWarning for each sensor of a chain ("sensor ID"), `ids` and `accounts` in the instrument's order.
std::string chainFieldWarnings(const std::vector<int>& ids, const std::vector<FieldAccount>& accounts);

}  // namespace flexnav
