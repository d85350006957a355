#pragma once
// The AHRS's free constants chosen leave-one-trial-out (leave_one_trial_out.h) over a declared
// grid (ahrs_candidates.h): each (set, trial) is run once and its error reused by every fold.
// Simulated cases can join the choice ("for choosing") or be scored only ("held out"), with the
// defaults and with the set chosen on everything, to see whether a proposal holds off the trials.
#include <cstddef>
#include <functional>
#include <vector>

#include "core/orientation/ahrs_candidates.h"
#include "core/orientation/leave_one_trial_out.h"
#include "core/orientation/orientation_error.h"
#include "core/orientation/orientation_trial.h"

namespace flexnav {

/// errors[set][trial]
using ErrorTable = std::vector<std::vector<OrientationErrorRms>>;
/// Called after each set with the sets done and the total.
using SetProgress = std::function<void(size_t done, size_t total)>;

/// Which estimate is scored: the live AHRS or the replay smoother (orientation_smoother.h).
enum class OrientationFilter { kLive, kSmoother };

OrientationErrorRms scoreTrial(const OrientationTrial& trial, const AhrsSettings& settings,
                               OrientationFilter filter = OrientationFilter::kLive);
ErrorTable scoreSets(const std::vector<AhrsSettings>& sets, const std::vector<OrientationTrial>& trials,
                     OrientationFilter filter = OrientationFilter::kLive);
/// The total RMS of each entry.
ScoreTable totalErrors(const ErrorTable& errors);

struct AhrsChoiceCases {
  std::vector<OrientationTrial> trials;        // left out one at a time
  std::vector<OrientationTrial> for_choosing;  // join every fold's choice
  std::vector<OrientationTrial> held_out;      // never chosen on
  OrientationFilter filter = OrientationFilter::kLive;  // what each set is scored through
};

struct AhrsChoiceReport {
  std::vector<AhrsSettings> sets;  // the candidates; sets[0] is the base (the defaults)
  ErrorTable trials, for_choosing, held_out;  // errors[set][case]
  LotoResult loto;
  size_t chosen_on_all = 0;  // on every trial and the cases for choosing: what would be proposed
};

AhrsChoiceReport chooseAhrsSettings(const AhrsChoiceCases& cases, const std::vector<CandidateConstant>& grid,
                                    const AhrsSettings& base = {}, const SetProgress& progress = {});

/// The settings each fold chose, in trial order.
std::vector<AhrsSettings> foldChoices(const AhrsChoiceReport& report);

}  // namespace flexnav
