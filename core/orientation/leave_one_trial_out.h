#pragma once
// Leave-one-trial-out choice among candidate parameter sets: for each trial, the set with the
// lowest mean error over the *other* trials (and over any cases declared for choosing, each
// weighing as one trial) is chosen, and the held-out trial is scored with it. The mean of those
// held-out scores is what the choice is worth on a trial it has not seen; the in-sample best is
// not. Ties go to the earlier set (list the default first).
#include <cstddef>
#include <vector>

namespace flexnav {

/// scores[set][item]: one error per candidate set and trial (or case); every row the same length.
using ScoreTable = std::vector<std::vector<double>>;

struct LotoFold {
  size_t held_out = 0;     // the trial left out
  size_t chosen_set = 0;   // the set chosen on the others
  double score = 0.0;      // the held-out trial's error with it
};

struct LotoResult {
  std::vector<LotoFold> folds;  // one per trial, in trial order
  double mean = 0.0;            // of the held-out scores
};

/// `extra` (optional, scores[set][case]): cases that join every fold's choice and are never held
/// out. Throws std::invalid_argument for no sets, fewer than two trials, or ragged tables.
LotoResult leaveOneTrialOut(const ScoreTable& trials, const ScoreTable& extra = {});

/// The set with the lowest mean over all trials and `extra` cases, leaving out `skip` (a trial
/// index; none for trials.size()).
size_t bestSet(const ScoreTable& trials, const ScoreTable& extra, size_t skip);

/// The mean of one set's row.
double meanScore(const ScoreTable& scores, size_t set);

}  // namespace flexnav
