// The AHRS's free constants chosen leave-one-trial-out, on the BROAD excerpts and on simulated
// cases beyond the slow-rotation suite (core/sim/ahrs_test_cases.h).
#include <set>

#include <gtest/gtest.h>

#include "core/orientation/ahrs_selection.h"
#include "core/sim/ahrs_test_cases.h"
#include "io/files/broad_trials.h"

using namespace flexnav;

namespace {

const std::string kBroad = std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad/";

// The default's held-out bound, with margin over what was measured (total RMS, deg).
struct Bound {
  const char* starts;
  double max_deg;
};

void expectDefaultsWithin(const std::vector<OrientationTrial>& cases, const std::vector<Bound>& bounds) {
  ASSERT_EQ(cases.size(), bounds.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    ASSERT_EQ(cases[i].name.rfind(bounds[i].starts, 0), 0u) << cases[i].name;
    EXPECT_LT(scoreTrial(cases[i], {}).total_deg, bounds[i].max_deg) << cases[i].name;
  }
}

}  // namespace

TEST(AhrsTestCases, HalfForChoosingHalfHeldOutEachKindInBoth) {
  const std::vector<AhrsTestCase> cases = ahrsTestCases();
  ASSERT_EQ(cases.size(), 10u);
  std::set<std::string> names;
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].for_choosing, i % 2 == 0) << cases[i].trial.name;  // each kind: one for choosing, then one held out
    names.insert(cases[i].trial.name);
    EXPECT_EQ(cases[i].trial.samples.size(), cases[i].trial.reference.size());
    EXPECT_GT(cases[i].trial.samples.back().t_s, 45.0);
  }
  EXPECT_EQ(names.size(), 10u);
  EXPECT_EQ(ahrsTestTrials(true).size(), 5u);
  EXPECT_EQ(ahrsTestTrials(false).size(), 5u);
}

TEST(AhrsTestCases, TheDefaultsHoldOnTheHeldOutCases) {
  // Measured with the defaults: 0.61, 2.10, 0.77, 0.55, 0.74 deg.
  const std::vector<Bound> bounds = {
      {"attached magnet 78 uT", 1.0}, {"magnet 0.36 A m^2", 3.0}, {"vibration 2 m/s^2", 1.2},
      {"steady 3 deg/s", 0.9},        {"180 deg turns", 1.2}};
  expectDefaultsWithin(ahrsTestTrials(false), bounds);
}

TEST(AhrsTestCases, TheDefaultsOnTheCasesForChoosing) {
  // Measured: 1.24 (8.60 while the turn in which the magnet came joined the offset's estimate:
  // it was trusted 45 s in while still 19 uT off, and the heading followed it), 1.26, 0.48, 0.76,
  // 0.42 deg.
  const std::vector<Bound> bounds = {
      {"attached magnet 150 uT", 1.6}, {"magnet 0.5 A m^2", 1.8}, {"vibration 3 m/s^2", 0.8},
      {"steady 1 deg/s", 1.1},          {"120 deg turns", 0.7}};
  expectDefaultsWithin(ahrsTestTrials(true), bounds);
}

TEST(AhrsSelection, LeavesEachBroadExcerptOutInTurn) {
  AhrsChoiceCases cases;
  cases.trials = {readBroadTrial(kBroad + "01_undisturbed_slow_rotation_A.csv"),
                  readBroadTrial(kBroad + "28_disturbed_stationary_magnet_A.csv")};
  const std::vector<CandidateConstant> grid = {{"tau_mag_s", &AhrsSettings::tau_mag_s, {9.0, 15.0, 25.0}}};
  size_t progress_calls = 0;
  AhrsSettings base;
  base.tau_mag_s = 15.0;  // a base outside the grid's values but its first set
  const AhrsChoiceReport r = chooseAhrsSettings(cases, grid, base, [&](size_t done, size_t total) {
    EXPECT_EQ(done, ++progress_calls);
    EXPECT_EQ(total, 3u);
  });
  ASSERT_EQ(r.sets.size(), 3u);
  EXPECT_EQ(r.sets[0].tau_mag_s, 15.0);  // the default first
  EXPECT_EQ(progress_calls, 3u);
  ASSERT_EQ(r.loto.folds.size(), 2u);
  for (const LotoFold& f : r.loto.folds) {
    const size_t other = 1 - f.held_out;
    // Chosen on the other excerpt alone: its best set, scored on the held-out one.
    for (size_t s = 0; s < r.sets.size(); ++s) EXPECT_LE(r.trials[f.chosen_set][other].total_deg, r.trials[s][other].total_deg);
    EXPECT_DOUBLE_EQ(f.score, scoreTrial(cases.trials[f.held_out], r.sets[f.chosen_set]).total_deg);
  }
  // The defaults' errors, as `eval-orientation --batch tests/data/broad` prints them.
  EXPECT_NEAR(r.trials[0][0].total_deg, 2.58, 0.01);
  EXPECT_NEAR(r.trials[0][1].total_deg, 0.87, 0.01);
  // Measured: 25 s does best on both excerpts (a mean of 1.44 deg), so each fold chooses it.
  for (const LotoFold& f : r.loto.folds) EXPECT_EQ(r.sets[f.chosen_set].tau_mag_s, 25.0);
  EXPECT_NEAR(r.loto.mean, 1.44, 0.01);
  EXPECT_EQ(r.sets[r.chosen_on_all].tau_mag_s, 25.0);
}

TEST(AhrsSelection, SimulatedCasesJoinTheChoiceOrAreOnlyScored) {
  // Three simulated cases in the trials' place; on each, tau_mag_s 9 does best (measured). The
  // base is 15 s, outside the grid: it joins it, first.
  const std::vector<OrientationTrial> for_choosing = ahrsTestTrials(true), held_out = ahrsTestTrials(false);
  AhrsChoiceCases cases;
  cases.trials = {for_choosing[1], for_choosing[2], for_choosing[3]};
  cases.held_out = {held_out[4]};
  const std::vector<CandidateConstant> grid = {{"tau_mag_s", &AhrsSettings::tau_mag_s, {9.0, 25.0}}};
  AhrsSettings base;
  base.tau_mag_s = 15.0;
  const AhrsChoiceReport alone = chooseAhrsSettings(cases, grid, base);
  ASSERT_EQ(alone.sets.size(), 3u);
  EXPECT_EQ(alone.sets[0].tau_mag_s, 15.0);
  for (const LotoFold& f : alone.loto.folds) EXPECT_EQ(alone.sets[f.chosen_set].tau_mag_s, 9.0);
  // The held-out case is scored with every set, and chosen on by none.
  ASSERT_EQ(alone.held_out.size(), 3u);
  EXPECT_DOUBLE_EQ(alone.held_out[0][0].total_deg, scoreTrial(held_out[4], base).total_deg);
  // A case for choosing weighs as one more trial in every fold: the 0.36 A m^2 magnet passed at
  // 7 cm is followed least with 25 s, by more than the two trials differ, so every fold turns.
  cases.trials = {for_choosing[2], for_choosing[4]};
  const AhrsChoiceReport two = chooseAhrsSettings(cases, grid, base);
  for (const LotoFold& f : two.loto.folds) EXPECT_EQ(two.sets[f.chosen_set].tau_mag_s, 9.0);
  cases.for_choosing = {held_out[1]};
  const AhrsChoiceReport joined = chooseAhrsSettings(cases, grid, base);
  for (const LotoFold& f : joined.loto.folds) EXPECT_EQ(joined.sets[f.chosen_set].tau_mag_s, 25.0);
  EXPECT_EQ(joined.sets[joined.chosen_on_all].tau_mag_s, 25.0);
  EXPECT_DOUBLE_EQ(joined.held_out[0][0].total_deg, alone.held_out[0][0].total_deg);
}
