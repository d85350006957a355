// Key frames spread over a run (core/common/key_frames.h): round(k (count - 1) / keys), by hand.
#include <gtest/gtest.h>

#include "core/common/key_frames.h"

using namespace flexnav;

TEST(KeyFrames, EvenlySpreadTheLastIncluded) {
  EXPECT_EQ(keyFrameIndices(11, 2), (std::vector<size_t>{5, 10}));
  EXPECT_EQ(keyFrameIndices(7, 4), (std::vector<size_t>{2, 3, 5, 6}));  // 1.5, 3, 4.5, 6: halves round up
  EXPECT_EQ(keyFrameIndices(1, 2), (std::vector<size_t>{0, 0}));
  EXPECT_TRUE(keyFrameIndices(0, 3).empty());
  EXPECT_TRUE(keyFrameIndices(10, 0).empty());
}
