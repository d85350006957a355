#pragma once
// Units and physical constants used across FlexNav.
// Geometry is in mm, time in s, angular rate in rad/s, specific force in m/s^2,
// magnetic field in uT. Names carry the unit where it is not obvious.

namespace flexnav {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kStandardGravity_mps2 = 9.80665;  // CGPM 1901
constexpr double kMmPerM = 1000.0;
constexpr double kMsPerS = 1000.0;

/// Options given in milliseconds (--every-ms) as the seconds the pipeline takes.
constexpr double secondsOfMs(double ms) { return ms / kMsPerS; }
/// The time between events at `rate_hz` (a shape per picture at --fps).
constexpr double periodOf_s(double rate_hz) { return 1.0 / rate_hz; }

}  // namespace flexnav
