#pragma once
// The AHRS constants that have no physical or published reason, and the few values of each that
// a leave-one-trial-out choice (leave_one_trial_out.h) may pick from: a small declared product
// grid, so that the choice cannot fit the trials by searching wide.
#include <string>
#include <vector>

#include "core/orientation/ahrs.h"

namespace flexnav {

struct CandidateConstant {
  std::string name;               // as in AhrsSettings
  double AhrsSettings::*member;
  std::vector<double> values;
};

/// The constants without a physical or published reason: tau_mag_s, mag_delay_s and rest_s (12 sets).
std::vector<CandidateConstant> ahrsCandidateGrid();
/// Those and the rest limits rest_turn_deg and rest_field_sigmas (108 sets), which have reasons
/// but decide single rests on BROAD: to see what choosing them there is worth.
std::vector<CandidateConstant> ahrsWideCandidateGrid();

/// The product of the grid's values over `base`, `base`'s own value first in each constant (added
/// where the grid lacks it), so that the first set is `base` itself and ties go to it.
std::vector<AhrsSettings> candidateSettings(const std::vector<CandidateConstant>& grid, const AhrsSettings& base = {});

/// "tau_mag_s 15, mag_delay_s 0, ...": the grid's constants as `settings` has them.
std::string describeCandidate(const std::vector<CandidateConstant>& grid, const AhrsSettings& settings);

/// Per constant of the grid, how many of `chosen` have `base`'s value.
std::vector<int> timesKeepingBase(const std::vector<CandidateConstant>& grid, const std::vector<AhrsSettings>& chosen,
                                  const AhrsSettings& base = {});

}  // namespace flexnav
