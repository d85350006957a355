#pragma once
// The gain of a first-order low-pass with time constant `tau_s` over one step of `period_s`:
// the exact discretisation, right for any sample rate.
#include <cmath>

namespace flexnav {

inline double lowpassGain(double tau_s, double period_s) { return 1.0 - std::exp(-period_s / tau_s); }

}  // namespace flexnav
