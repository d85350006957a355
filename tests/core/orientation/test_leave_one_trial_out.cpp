// Leave-one-trial-out choice on score tables whose answer is known, and the AHRS's candidate grid.
#include <gtest/gtest.h>

#include "core/orientation/ahrs_candidates.h"
#include "core/orientation/leave_one_trial_out.h"

using namespace flexnav;

namespace {
// Three sets on four trials. Set 1 is best on trials 0-2 and worst on trial 3, set 2 the reverse;
// set 0 is middling everywhere.
const ScoreTable kScores = {
    {2.0, 2.0, 2.0, 2.0},
    {1.0, 1.0, 1.0, 5.0},
    {3.0, 3.0, 3.0, 0.5},
};
}  // namespace

TEST(LeaveOneTrialOut, EachFoldChoosesOnTheOtherTrialsOnly) {
  const LotoResult r = leaveOneTrialOut(kScores);
  ASSERT_EQ(r.folds.size(), 4u);
  // Without trial 0: set 1 means (1+1+5)/3 = 2.33, set 0 2.0, set 2 2.17: set 0.
  for (size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(r.folds[t].held_out, t);
    EXPECT_EQ(r.folds[t].chosen_set, 0u) << t;
    EXPECT_DOUBLE_EQ(r.folds[t].score, 2.0);
  }
  // Without trial 3: set 1 is best on the rest (1.0) and scores 5.0 on it.
  EXPECT_EQ(r.folds[3].chosen_set, 1u);
  EXPECT_DOUBLE_EQ(r.folds[3].score, 5.0);
  EXPECT_DOUBLE_EQ(r.mean, (2.0 * 3 + 5.0) / 4);
  // In sample, sets 0 and 1 tie at 2.0 (set 2: 2.375): the earlier is kept.
  EXPECT_EQ(bestSet(kScores, {}, 4), 0u);
  EXPECT_DOUBLE_EQ(meanScore(kScores, 2), 2.375);
}

TEST(LeaveOneTrialOut, CasesForChoosingJoinEveryFoldAsOneTrialEach) {
  // One extra case on which set 2 is far best: it moves every fold to set 2.
  const ScoreTable extra = {{2.0}, {2.0}, {-6.0}};
  const LotoResult r = leaveOneTrialOut(kScores, extra);
  // Fold 0: set 0 (2+2+2+2)/4 = 2.0, set 1 (1+1+5+2)/4 = 2.25, set 2 (3+3+0.5-6)/4 = 0.125.
  EXPECT_EQ(r.folds[0].chosen_set, 2u);
  EXPECT_DOUBLE_EQ(r.folds[0].score, 3.0);
  // Fold 3: set 2 (3+3+3-6)/4 = 0.75 still beats set 1 (1+1+1+2)/4 = 1.25.
  EXPECT_EQ(r.folds[3].chosen_set, 2u);
  EXPECT_DOUBLE_EQ(r.mean, (3.0 * 3 + 0.5) / 4);
}

TEST(LeaveOneTrialOut, TiesKeepTheEarlierSet) {
  const LotoResult r = leaveOneTrialOut({{1.0, 1.0}, {1.0, 1.0}});
  EXPECT_EQ(r.folds[0].chosen_set, 0u);
  EXPECT_EQ(r.folds[1].chosen_set, 0u);
}

TEST(LeaveOneTrialOut, RefusesTablesItCannotChooseFrom) {
  EXPECT_THROW(leaveOneTrialOut({}), std::invalid_argument);
  EXPECT_THROW(leaveOneTrialOut({{1.0}}), std::invalid_argument);             // one trial
  EXPECT_THROW(leaveOneTrialOut({{1.0, 2.0}, {1.0}}), std::invalid_argument);  // ragged
  EXPECT_THROW(leaveOneTrialOut({{1.0, 2.0}, {1.0, 2.0}}, {{1.0}}), std::invalid_argument);  // extra for one set only
}

TEST(AhrsCandidates, TheGridsProductStartsWithTheDefaults) {
  const std::vector<CandidateConstant> grid = ahrsCandidateGrid();
  const std::vector<AhrsSettings> sets = candidateSettings(grid);
  ASSERT_EQ(sets.size(), 12u);
  EXPECT_EQ(candidateSettings(ahrsWideCandidateGrid()).size(), 108u);
  const AhrsSettings defaults;
  EXPECT_EQ(describeCandidate(grid, sets[0]), describeCandidate(grid, defaults));
  EXPECT_EQ(describeCandidate(grid, defaults), "tau_mag_s 25, mag_delay_s 0, rest_s 1");
  for (size_t i = 0; i < sets.size(); ++i)
    for (size_t j = i + 1; j < sets.size(); ++j) EXPECT_NE(describeCandidate(grid, sets[i]), describeCandidate(grid, sets[j]));
  // The constants outside the grid stay as the base has them.
  AhrsSettings base;
  base.tau_acc_s = 4.0;
  for (const AhrsSettings& s : candidateSettings(grid, base)) EXPECT_EQ(s.tau_acc_s, 4.0);
}

TEST(AhrsCandidates, CountsTheChoicesThatKeepEachDefault) {
  const std::vector<CandidateConstant> grid = ahrsCandidateGrid();
  AhrsSettings fast;
  fast.tau_mag_s = 15.0;
  const std::vector<int> kept = timesKeepingBase(grid, {AhrsSettings{}, fast, fast});
  EXPECT_EQ(kept, (std::vector<int>{1, 3, 3}));
}
