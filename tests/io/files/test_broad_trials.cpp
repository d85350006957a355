// BROAD trials read as orientation trials: a folder's CSVs in name order, and no folder without any.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "io/files/broad_trials.h"
#include "tests/error_text.h"

using namespace flexnav;
using flexnav::testing::errorOf;

TEST(BroadTrials, AFoldersTrialsInNameOrderEachWithItsReference) {
  const std::vector<OrientationTrial> trials = readBroadTrials(std::string(FLEXNAV_SOURCE_DIR) + "/tests/data/broad");
  ASSERT_EQ(trials.size(), 2u);  // README.md is no trial
  EXPECT_EQ(trials[0].name, "01_undisturbed_slow_rotation_A");
  EXPECT_EQ(trials[1].name, "28_disturbed_stationary_magnet_A");
  for (const OrientationTrial& t : trials) {
    EXPECT_EQ(t.samples.size(), t.reference.size());
    EXPECT_EQ(t.samples.size(), t.counts.size());
  }
  // The movement flags: 6059 and 5011 (of which those with an optical reference, 6036 and 4999,
  // are scored: eval-orientation prints those).
  EXPECT_EQ(std::count(trials[0].counts.begin(), trials[0].counts.end(), true), 6059);
  EXPECT_EQ(std::count(trials[1].counts.begin(), trials[1].counts.end(), true), 5011);
}

TEST(BroadTrials, AFolderWithoutTrialsIsAnError) {
  const std::filesystem::path empty = std::filesystem::temp_directory_path() / "flexnav_no_broad_trials";
  std::filesystem::create_directories(empty);
  EXPECT_EQ(errorOf([&] { readBroadTrials(empty.string()); }), empty.string() + ": no .csv trials");
  std::filesystem::remove(empty);
}
