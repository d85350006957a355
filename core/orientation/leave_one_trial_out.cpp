#include "core/orientation/leave_one_trial_out.h"

#include <stdexcept>
#include <string>

namespace flexnav {

namespace {

void checkShape(const ScoreTable& trials, const ScoreTable& extra) {
  if (trials.empty()) throw std::invalid_argument("no candidate sets to choose from");
  if (trials.front().size() < 2) throw std::invalid_argument("leaving one trial out needs at least 2 trials");
  if (!extra.empty() && extra.size() != trials.size())
    throw std::invalid_argument("the cases for choosing have " + std::to_string(extra.size()) + " sets of scores, the trials " +
                                std::to_string(trials.size()));
  for (size_t s = 0; s < trials.size(); ++s)
    if (trials[s].size() != trials.front().size() || (!extra.empty() && extra[s].size() != extra.front().size()))
      throw std::invalid_argument("set " + std::to_string(s) + " was not scored on every trial and case");
}

double trainingMean(const ScoreTable& trials, const ScoreTable& extra, size_t set, size_t skip) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t t = 0; t < trials[set].size(); ++t) {
    if (t == skip) continue;
    sum += trials[set][t];
    ++n;
  }
  if (!extra.empty())
    for (double e : extra[set]) {
      sum += e;
      ++n;
    }
  return sum / n;
}

}  // namespace

size_t bestSet(const ScoreTable& trials, const ScoreTable& extra, size_t skip) {
  checkShape(trials, extra);
  size_t best = 0;
  double best_mean = trainingMean(trials, extra, 0, skip);
  for (size_t s = 1; s < trials.size(); ++s) {
    const double m = trainingMean(trials, extra, s, skip);
    if (m < best_mean) {  // strictly: a tie keeps the earlier set
      best = s;
      best_mean = m;
    }
  }
  return best;
}

LotoResult leaveOneTrialOut(const ScoreTable& trials, const ScoreTable& extra) {
  checkShape(trials, extra);
  LotoResult r;
  const size_t n = trials.front().size();
  for (size_t t = 0; t < n; ++t) {
    const size_t chosen = bestSet(trials, extra, t);
    r.folds.push_back({t, chosen, trials[chosen][t]});
    r.mean += trials[chosen][t] / n;
  }
  return r;
}

double meanScore(const ScoreTable& scores, size_t set) {
  double sum = 0.0;
  for (double s : scores.at(set)) sum += s;
  return scores[set].empty() ? 0.0 : sum / scores[set].size();
}

}  // namespace flexnav
