// PLUS sequence files: FlexNav's own written and read back; a file as PlusServer writes one
// (extra fields, a tool MISSING in some frames); every malformed file refused in one line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "io/files/plus_sequence.h"
#include "io/files/plus_track.h"

namespace flexnav {
namespace {

Eigen::Matrix4d pose(double angle_rad, const Eigen::Vector3d& t_mm) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m.block<3, 1>(0, 3) = t_mm;
  return m;
}

constexpr const char* kHeader =
    "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\nCompressedData = False\n"
    "DimSize = 0 0 3\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nKinds = domain domain list\n"
    "UltrasoundImageOrientation = MF\n";

// Three frames as PlusServer records a probe and a stylus; the stylus is out of view in frame 1.
std::string plusServerFile() {
  std::string text = kHeader;
  for (int n = 0; n < 3; ++n) {
    const std::string f = "Seq_Frame000" + std::to_string(n) + "_";
    text += f + "FrameNumber = " + std::to_string(100 + n) + "\n";
    text += f + "ProbeToTrackerTransform = 1 0 0 " + std::to_string(10 * n) + " 0 1 0 5 0 0 1 -3 0 0 0 1\n";
    text += f + "ProbeToTrackerTransformStatus = OK\n";
    text += f + "StylusToTrackerTransform = 0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1\n";
    text += f + "StylusToTrackerTransformStatus = " + std::string(n == 1 ? "MISSING" : "OK") + "\n";
    text += f + "Timestamp = " + std::to_string(1234.5 + 0.05 * n) + "\n";
    text += f + "ImageStatus = INVALID\n";
  }
  return text + "ElementDataFile = LOCAL\n";
}

TEST(PlusSequence, WhatFlexNavWritesReadsBackToTheSameMatrices) {
  PlusSequence written;
  written.timestamps_s = {0.5, 0.6, 0.7};
  written.transforms["BaseToTracker"] = {pose(0.1, {1, 2, 3}), pose(0.2, {4, 5, 6}), pose(0.3, {7, 8, 9})};
  written.transforms["Sensor07ToTracker"] = {pose(-1.0, {100, -50, 20}), std::nullopt, pose(2.5, {-900.125, 0, 1e5})};
  const PlusSequence read = parsePlusSequence(plusSequenceText(written), "written.seq.mha");
  ASSERT_EQ(read.timestamps_s.size(), 3u);
  EXPECT_NEAR(read.timestamps_s[2], 0.7, 1e-9);
  ASSERT_EQ(read.transforms.size(), 2u);
  for (const auto& [name, track] : written.transforms)
    for (size_t n = 0; n < 3; ++n) {
      ASSERT_EQ(read.transforms.at(name)[n].has_value(), track[n].has_value()) << name << " " << n;
      if (track[n]) {
        EXPECT_LT((*read.transforms.at(name)[n] - *track[n]).cwiseAbs().maxCoeff(), 1e-4) << name << " " << n;
      }
    }
}

TEST(PlusSequence, AnInvalidPoseIsWrittenWithItsMatrixAndReadBackAsNotUsable) {
  PlusSequence written;
  written.timestamps_s = {0.5, 0.6};
  written.transforms["Sensor07ToTracker"] = {pose(0.1, {1, 2, 3}), pose(0.2, {4, 5, 6})};
  written.invalid["Sensor07ToTracker"] = {false, true};
  const std::string text = plusSequenceText(written);
  EXPECT_NE(text.find("Seq_Frame0000_Sensor07ToTrackerTransformStatus = OK\n"), std::string::npos);
  EXPECT_NE(text.find("Seq_Frame0001_Sensor07ToTrackerTransformStatus = INVALID\n"), std::string::npos);
  // Its matrix kept, not the identity a MISSING one gets: the 4th number is x = 4 mm.
  const size_t line = text.find("Seq_Frame0001_Sensor07ToTrackerTransform = ");
  ASSERT_NE(line, std::string::npos);
  std::istringstream numbers(text.substr(line + 43, text.find('\n', line) - line - 43));
  double m[4] = {};
  for (double& v : m) numbers >> v;
  EXPECT_NEAR(m[3], 4.0, 1e-9);
  const PlusSequence read = parsePlusSequence(text, "written.seq.mha");
  EXPECT_TRUE(read.transforms.at("Sensor07ToTracker")[0].has_value());
  EXPECT_FALSE(read.transforms.at("Sensor07ToTracker")[1].has_value());
}

TEST(PlusSequence, APlusServerFileGivesEachToolsTrackWithoutItsMissingFrames) {
  const PlusSequence s = parsePlusSequence(plusServerFile(), "plus.igs.mha");
  ASSERT_EQ(s.timestamps_s.size(), 3u);
  EXPECT_NEAR(s.timestamps_s[1], 1234.55, 1e-9);
  const auto& probe = s.transforms.at("ProbeToTracker");
  const auto& stylus = s.transforms.at("StylusToTracker");
  EXPECT_TRUE(probe[1].has_value());
  EXPECT_NEAR((*probe[2])(0, 3), 20.0, 1e-12);
  EXPECT_FALSE(stylus[1].has_value());
  EXPECT_NEAR((*stylus[2])(1, 0), 1.0, 1e-12);
}

TEST(PlusTrack, AToolsOkFramesAsPosesWithTheirTimesAndTheOthersCounted) {
  const PlusSequence s = parsePlusSequence(plusServerFile(), "plus.igs.mha");
  EXPECT_EQ(plusFramesOk(s, "ProbeToTracker"), 3u);
  EXPECT_EQ(plusFramesOk(s, "StylusToTracker"), 2u);
  EXPECT_EQ(plusFramesOk(s, "NoneToTracker"), 0u);
  const PlusTrackPoses stylus = plusTrackPoses(s, "StylusToTracker");
  ASSERT_EQ(stylus.poses.size(), 2u);
  EXPECT_EQ(stylus.frames_left_out, 1u);
  EXPECT_NEAR(stylus.poses[1].first, 1234.6, 1e-9);  // frame 2: frame 1 is MISSING
  EXPECT_LT((stylus.poses[1].second.position_mm - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
  // 90 deg about z: x goes to y.
  EXPECT_LT((stylus.poses[1].second.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(plusTransformName("StylusToTrackerTransform"), "StylusToTracker");
  EXPECT_EQ(plusTransformName("StylusToTracker"), "StylusToTracker");
  EXPECT_EQ(plusTransformName("Transform"), "Transform");
}

TEST(PlusTrack, AnOkFrameThatIsNoRigidPoseIsRefusedNamingIt) {
  std::string text = plusServerFile();
  const std::string scaled = "Seq_Frame0002_ProbeToTrackerTransform = 2 0 0 20";
  text.replace(text.find("Seq_Frame0002_ProbeToTrackerTransform = 1 0 0 20"), scaled.size(), scaled);
  const PlusSequence s = parsePlusSequence(text, "plus.igs.mha");
  try {
    plusTrackPoses(s, "ProbeToTracker");
    ADD_FAILURE() << "a scaled matrix accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ProbeToTrackerTransform, frame 2: not rigid"), std::string::npos) << e.what();
  }
}

void expectRefused(const std::string& text, const std::string& reason) {
  try {
    parsePlusSequence(text, "bad.mha");
    ADD_FAILURE() << "accepted; expected: " << reason;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(PlusSequence, MalformedFilesAreRefusedInOneLine) {
  const std::string good = plusServerFile();
  expectRefused("ply\nformat ascii 1.0\n", "bad.mha: line 1: not a 'Name = value' line");
  expectRefused("NDims = 3\n", "not a MetaImage (.mha) file");
  expectRefused(replaced(good, "DimSize = 0 0 3", "DimSize = 64 48 3"), "line 6: DimSize must be 0 0 N");
  expectRefused(replaced(good, "DimSize = 0 0 3", "DimSize = 0 0 4"), "DimSize says 4 frames, the file has 3");
  expectRefused(replaced(good, "0 1 0 5 0 0 1 -3 0 0 0 1\nSeq_Frame0001", "0 1 0 5 0 0 1 -3 0 0 1\nSeq_Frame0001"),
                "a transform needs 16 numbers, not 15");
  expectRefused(replaced(good, "1 0 0 0 0 1 0 5", "1 0 0 nan 0 1 0 5"), "a transform: a value is not finite");
  expectRefused(replaced(good, "1 0 0 0 0 1 0 5", "1 0 0 1e7 0 1 0 5"), "more than 1 km");
  expectRefused(replaced(good, "0 0 1 -3 0 0 0 1", "0 0 1 -3 0 0 1 1"), "last row is not 0 0 0 1");
  expectRefused(replaced(good, "1 0 0 0 0 1 0 5", "1 0 0 x 0 1 0 5"), "line 12: 'x' is not a number");
  expectRefused(replaced(good, "1 0 0 0 0 1 0 5", "1 0 0 0\x01 0 1 0 5"), "'0\\x01' is not a number");
  expectRefused(replaced(good, "Seq_Frame0002_Timestamp = 1234.6", "Seq_Frame0002_Timestamp = 1234.0"),
                "frame 2's timestamp does not increase");
  expectRefused(replaced(good, "Seq_Frame0001_Timestamp", "Seq_Frame0001_Timestump"), "frame 1 has no Timestamp");
  expectRefused(replaced(good, "ElementDataFile = LOCAL\n", ""), "no ElementDataFile line (cut short?)");
  std::string renumbered = good;
  for (size_t at = renumbered.find("Seq_Frame0001_"); at != std::string::npos; at = renumbered.find("Seq_Frame0001_"))
    renumbered.replace(at, 14, "Seq_Frame0005_");
  expectRefused(renumbered, "frame 1 is missing");
}

}  // namespace
}  // namespace flexnav
