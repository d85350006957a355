// Tracker poses that lie, judged where they enter the live path: the one pose check every source
// shares (a zero matrix, one scaled 1000x, 3.4e38 mm, NaN), the gate's counts by reason, stamps
// off the host clock, repeated or going back; the base track whose newest stamp wins when stamps
// go back (a pose stamped ahead never holds it, live or in a replay); the warning lines when poses
// stop or are all refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/pose_check.h"
#include "io/live/base_feed_report.h"
#include "io/live/live_base_track.h"
#include "io/live/tracker_pose_gate.h"

using namespace flexnav;

namespace {

constexpr std::uint64_t kNow_us = 1'800'000'000'000'000ull;

Eigen::Matrix4d turned(double x_mm) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m(0, 3) = x_mm;
  return m;
}

TrackerTransform sent(const Eigen::Matrix4d& m, std::uint64_t stamp_us = kNow_us, std::uint64_t received_us = kNow_us) {
  return TrackerTransform{stamp_us, received_us, m};
}

}  // namespace

TEST(PoseCheck, ZeroScaledFarAndNonFiniteMatricesAreNoPoses) {
  EXPECT_EQ(transformFault(turned(10.0)), PoseFault::kNone);
  Eigen::Matrix4d zero = Eigen::Matrix4d::Zero();
  zero(3, 3) = 1.0;
  EXPECT_EQ(transformFault(zero), PoseFault::kNotRigid);  // Eigen makes it a 180 deg turn about x
  Eigen::Matrix4d scaled = turned(10.0);
  scaled.block<3, 3>(0, 0) *= 1000.0;
  EXPECT_EQ(transformFault(scaled), PoseFault::kNotRigid);
  Eigen::Matrix4d mirrored = turned(10.0);
  mirrored.col(0) *= -1.0;  // orthonormal, determinant -1
  EXPECT_EQ(transformFault(mirrored), PoseFault::kNotRigid);
  EXPECT_EQ(transformFault(turned(3.4e38)), PoseFault::kTooFar);
  EXPECT_EQ(transformFault(turned(std::numeric_limits<double>::quiet_NaN())), PoseFault::kNotFinite);
  EXPECT_EQ(transformFault(turned(std::numeric_limits<double>::infinity())), PoseFault::kNotFinite);
  Eigen::Matrix4d float_rounded = turned(10.0);
  float_rounded(0, 0) += 1e-6;  // float matrices: orthonormal to 1e-7, within the tolerance
  EXPECT_EQ(transformFault(float_rounded), PoseFault::kNone);
  EXPECT_EQ(poseFault({0, 0, 0}, Eigen::Quaterniond(2, 0, 0, 0)), PoseFault::kNotRigid);
  EXPECT_EQ(poseFault({2e6, 0, 0}, Eigen::Quaterniond::Identity()), PoseFault::kTooFar);
  const Pose pose = poseOfTransform(turned(10.0));
  EXPECT_NEAR((pose.orientation.toRotationMatrix() - turned(0).block<3, 3>(0, 0)).norm(), 0.0, 1e-12);
}

TEST(TrackerPoseGate, CountsEveryRefusalByItsReasonAndLetsOnlyPosesThrough) {
  TrackerPoseGate gate;
  Eigen::Matrix4d zero = Eigen::Matrix4d::Zero();
  zero(3, 3) = 1.0;
  Eigen::Matrix4d scaled = turned(5.0);
  scaled.block<3, 3>(0, 0) *= 1000.0;
  EXPECT_FALSE(gate.admit(sent(zero)));
  EXPECT_FALSE(gate.admit(sent(scaled)));
  EXPECT_FALSE(gate.admit(sent(turned(3.4e38))));
  EXPECT_FALSE(gate.admit(sent(turned(std::nan("")))));
  constexpr std::uint64_t kThreeYears_us = 3ull * 365 * 86400 * 1'000'000;
  EXPECT_FALSE(gate.admit(sent(turned(5.0), kNow_us + kThreeYears_us)));
  EXPECT_FALSE(gate.admit(sent(turned(5.0), kNow_us - 10'000'001)));
  const auto pose = gate.admit(sent(turned(5.0), kNow_us - 10'000'000));  // 10 s behind: the window's edge
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->unix_us, kNow_us - 10'000'000);
  EXPECT_EQ(pose->received_unix_us, kNow_us);
  EXPECT_NEAR(pose->pose.position_mm.x(), 5.0, 0.0);
  EXPECT_FALSE(gate.admit(sent(turned(6.0), kNow_us - 10'000'000)));  // its stamp again
  EXPECT_TRUE(gate.admit(sent(turned(6.0), kNow_us + 5'000'000)));
  EXPECT_TRUE(gate.admit(sent(turned(7.0), kNow_us)));  // back: admitted and counted
  const TrackerPoseRefusals& r = gate.refusals();
  EXPECT_EQ(r.not_rigid, 2u);
  EXPECT_EQ(r.beyond_1km, 1u);
  EXPECT_EQ(r.not_finite, 1u);
  EXPECT_EQ(r.stamp_off_clock, 2u);
  EXPECT_EQ(r.stamp_repeated, 1u);
  EXPECT_EQ(r.total(), 7u);
  EXPECT_EQ(gate.admitted(), 3u);
  EXPECT_EQ(gate.stampsBack(), 1u);
  EXPECT_EQ(refusalSummary(r), "1 not finite, 1 beyond 1 km, 2 not rigid, 2 stamped over 10 s off the host clock, "
                               "1 stamped as the one before refused");
}

// A pose stamped 5 s ahead, then the tracker's own poses: the live base follows them at once.
TEST(LiveBaseTrack, AStampAheadNeverHoldsTheBase) {
  LiveBaseTrack track;
  Pose at;
  for (int k = 0; k < 3; ++k) {
    at.position_mm.x() = k;
    track.add(kNow_us + k * 5000, at);
  }
  at.position_mm.x() = 100.0;
  track.add(kNow_us + 5'000'000, at);
  at.position_mm.x() = 3.0;
  track.add(kNow_us + 15000, at);
  at.position_mm.x() = 4.0;
  track.add(kNow_us + 20000, at);
  EXPECT_EQ(track.size(), 5u);  // the one stamped ahead replaced
  EXPECT_NEAR(track.at(kNow_us + 30000)->position_mm.x(), 4.0, 1e-12);
  EXPECT_NEAR(track.at(kNow_us + 17500)->position_mm.x(), 3.5, 1e-12);
}

// The recorded base the same way: replays follow the tracker after a pose stamped ahead.
TEST(LiveBaseTrack, ARecordingsBaseStampedAheadIsReplacedAsLive) {
  std::vector<TrackedPose> poses;
  for (int k = 0; k < 3; ++k) poses.push_back({kNow_us + k * 5000, kNow_us, Pose{{double(k), 0, 0}, {}}});
  poses.push_back({kNow_us + 5'000'000, kNow_us, Pose{{100, 0, 0}, {}}});
  poses.push_back({kNow_us + 15000, kNow_us, Pose{{3, 0, 0}, {}}});
  poses.push_back({kNow_us + 20000, kNow_us, Pose{{4, 0, 0}, {}}});
  const PoseTrack track = trackOfStamps(poses);
  EXPECT_NEAR(track.lastTime_s(), (kNow_us + 20000) * 1e-6, 1e-6);
  EXPECT_NEAR(track.at((kNow_us + 17500) * 1e-6).position_mm.x(), 3.5, 1e-3);
  EXPECT_NEAR(track.at((kNow_us + 30000) * 1e-6).position_mm.x(), 4.0, 1e-12);
}

TEST(BaseFeedWatch, WarnsOnceWhenPosesStopOrAreAllRefusedAndWhenTheyComeAgain) {
  BaseFeedWatch watch("127.0.0.1:1:Base");
  BaseFeedCounts c;
  EXPECT_FALSE(watch.check(c, 0.0));
  EXPECT_FALSE(watch.check(c, 10.0));  // none ever came: nothing stopped
  c.received = c.poses = 50;
  c.connected = true;
  EXPECT_FALSE(watch.check(c, 10.5));
  EXPECT_FALSE(watch.check(c, 12.4));
  EXPECT_EQ(watch.check(c, 12.5).value_or(""), "base 127.0.0.1:1:Base: no pose for 2 s (connected; 50 used, none refused)");
  EXPECT_FALSE(watch.check(c, 20.0));  // once
  c.received = c.poses = 51;
  EXPECT_EQ(watch.check(c, 20.1).value_or(""), "base 127.0.0.1:1:Base: poses again (51 so far)");
  for (int k = 1; k <= 19; ++k) {  // refused, up to 1.9 s after the last pose used
    c.received += 1;
    c.refused.not_rigid += 1;
    EXPECT_FALSE(watch.check(c, 20.1 + 0.1 * k));
  }
  c.received += 1;
  c.refused.not_rigid += 1;
  EXPECT_EQ(watch.check(c, 22.2).value_or(""), "base 127.0.0.1:1:Base: every pose refused for 2 s (20 not rigid refused)");
  EXPECT_EQ(baseFeedJson(c)["refused"]["not_rigid"], 20);
  EXPECT_EQ(baseFeedJson(c)["poses"], 51);
}

TEST(BaseFeedWatch, ATrackerThatStopsJustAfterARefusedPoseHasStoppedNotBeenRefused) {
  BaseFeedWatch watch("127.0.0.1:1:Base");
  BaseFeedCounts c;
  c.received = c.poses = 50;
  EXPECT_FALSE(watch.check(c, 10.0));
  c.received += 3;  // its last three poses lied, then it went away
  c.refused.not_finite = 3;
  EXPECT_FALSE(watch.check(c, 10.015));
  EXPECT_FALSE(watch.check(c, 12.0));  // the last used pose is 2 s old, the last refused one not yet
  EXPECT_EQ(watch.check(c, 12.015).value_or(""), "base 127.0.0.1:1:Base: no pose for 2 s (not connected; 50 used, 3 not finite refused)");
  EXPECT_FALSE(watch.check(c, 20.0));
}
