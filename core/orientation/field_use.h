#pragma once
// What one sample's magnetometer reading did for the heading (core/orientation/ahrs.h), and the
// limits that tell a live field from none.
#include <cstdint>

namespace flexnav {

enum class FieldUse : std::uint8_t {
  kWorld,          // gave the heading: the world's field (or one no turn has checked yet)
  kWorldOffset,    // gave the heading once a hard-iron offset found on the sensor was taken out
  kFollowsSensor,  // no heading: the field turns with the sensor, not the world (a magnet on it)
  kDisturbed,      // no heading: its strength or dip differ from the field learnt (a magnet or steel nearby)
  kDisagrees,      // no heading: it differs from the rest of the chain's field (ChainOrientation)
  kNone,           // no heading: weaker than any Earth field (vanished, missing)
  kDead,           // no heading: one reading repeated while the sensor turns
  kSaturated,      // no heading: an axis held at one reading stronger than any Earth field while the sensor turns
};
constexpr int kFieldUses = 8;

inline bool givesHeading(FieldUse use) { return use == FieldUse::kWorld || use == FieldUse::kWorldOffset; }

// The Earth's field is 22 uT at its weakest (South Atlantic); less is no field, or no magnetometer.
constexpr double kWeakestEarthField_uT = 10.0;
// And 67 uT at its strongest (near the south magnetic pole): an axis held above it is not the Earth's.
constexpr double kStrongestEarthField_uT = 67.0;
// A magnetometer's slowest output rate is 10 Hz (AK09916: 10-100 Hz), so a sample rate above it
// repeats readings for up to 0.1 s; five outputs alike are a dead one.
constexpr double kStuckField_s = 0.5;

}  // namespace flexnav
