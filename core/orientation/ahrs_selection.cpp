#include "core/orientation/ahrs_selection.h"

#include "core/orientation/orientation_smoother.h"

namespace flexnav {

OrientationErrorRms scoreTrial(const OrientationTrial& trial, const AhrsSettings& settings, OrientationFilter filter) {
  const std::vector<Eigen::Quaterniond> estimate = filter == OrientationFilter::kSmoother
                                                       ? smoothedOrientations(trial.samples, settings)
                                                       : ahrsOrientations(trial.samples, settings);
  return orientationErrorRms(estimate, trial.reference, trial.counts);
}

ErrorTable scoreSets(const std::vector<AhrsSettings>& sets, const std::vector<OrientationTrial>& trials,
                     OrientationFilter filter) {
  ErrorTable errors;
  for (const AhrsSettings& s : sets) {
    errors.emplace_back();
    for (const OrientationTrial& t : trials) errors.back().push_back(scoreTrial(t, s, filter));
  }
  return errors;
}

ScoreTable totalErrors(const ErrorTable& errors) {
  ScoreTable totals;
  for (const auto& row : errors) {
    totals.emplace_back();
    for (const OrientationErrorRms& e : row) totals.back().push_back(e.total_deg);
  }
  return totals;
}

AhrsChoiceReport chooseAhrsSettings(const AhrsChoiceCases& cases, const std::vector<CandidateConstant>& grid,
                                    const AhrsSettings& base, const SetProgress& progress) {
  AhrsChoiceReport r;
  r.sets = candidateSettings(grid, base);
  for (size_t s = 0; s < r.sets.size(); ++s) {
    const std::vector<AhrsSettings> one{r.sets[s]};
    r.trials.push_back(scoreSets(one, cases.trials, cases.filter).front());
    r.for_choosing.push_back(scoreSets(one, cases.for_choosing, cases.filter).front());
    r.held_out.push_back(scoreSets(one, cases.held_out, cases.filter).front());
    if (progress) progress(s + 1, r.sets.size());
  }
  const ScoreTable trials = totalErrors(r.trials);
  const ScoreTable extra = cases.for_choosing.empty() ? ScoreTable{} : totalErrors(r.for_choosing);
  r.loto = leaveOneTrialOut(trials, extra);
  r.chosen_on_all = bestSet(trials, extra, trials.front().size());
  return r;
}

std::vector<AhrsSettings> foldChoices(const AhrsChoiceReport& report) {
  std::vector<AhrsSettings> chosen;
  for (const LotoFold& f : report.loto.folds) chosen.push_back(report.sets[f.chosen_set]);
  return chosen;
}

}  // namespace flexnav
