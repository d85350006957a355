#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/files/fiducials.h"

using namespace flexnav;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flexnav_fid_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p.string();
}
FiducialSet sample() {
  return {{"F1", "F2", "tip"}, {{1.5, -2.0, 3.25}, {10, 20, 30}, {-4, 5, 60}}, AnatomicalConvention::kLps};
}
}  // namespace

TEST(Fiducials, EveryFormatRoundTrips) {
  for (const char* name : {"p.csv", "p.fcsv", "p.mrk.json"}) {
    const std::string path = scratch(name).string();
    writeFiducials(path, sample());
    const FiducialSet back = readFiducials(path);
    ASSERT_EQ(back.labels, sample().labels) << name;
    for (size_t i = 0; i < 3; ++i) EXPECT_LT((back.points_mm[i] - sample().points_mm[i]).norm(), 1e-6) << name;
    EXPECT_EQ(back.convention, std::string(name) == "p.csv" ? AnatomicalConvention::kNone : AnatomicalConvention::kLps);
  }
}

TEST(Fiducials, ReadsSlicerFilesAsSlicerWritesThem) {
  const std::string fcsv = write("s.fcsv",
      "# Markups fiducial file version = 4.11\n# CoordinateSystem = RAS\n"
      "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n"
      "vtkMRMLMarkupsFiducialNode_0,-12.5,30.1,4,0,0,0,1,1,1,0,A,,\nvtkMRMLMarkupsFiducialNode_1,3,4,5,0,0,0,1,1,1,0,B,,\n");
  const FiducialSet f = readFiducials(fcsv);
  EXPECT_EQ(f.convention, AnatomicalConvention::kRas);
  EXPECT_EQ(f.labels[1], "B");
  EXPECT_DOUBLE_EQ(f.points_mm[0].x(), -12.5);
  const std::string json = write("s.mrk.json",
      R"({"markups":[{"type":"Fiducial","coordinateSystem":"LPS","controlPoints":[{"label":"A","position":[12.5,-30.1,4]}]}]})");
  const FiducialSet j = readFiducials(json);
  // The same physical point: LPS (12.5, -30.1) is RAS (-12.5, 30.1).
  EXPECT_LT((inConvention(j, AnatomicalConvention::kRas).points_mm[0] - f.points_mm[0]).norm(), 1e-12);
}

TEST(Fiducials, MatchesByLabelAndRefusesMismatches) {
  const FiducialSet a = sample();
  FiducialSet b = sample();
  std::swap(b.labels[0], b.labels[2]);
  std::swap(b.points_mm[0], b.points_mm[2]);
  const MatchedFiducials m = matchByLabel(a, b);
  EXPECT_EQ(m.labels, a.labels);
  EXPECT_EQ(m.fixed[0], a.points_mm[0]);
  b.labels[1] = "F9";
  try {
    matchByLabel(a, b);
    FAIL() << "mismatched labels accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("only in moving [F2], only in fixed [F9]"), std::string::npos);
  }
}

TEST(Fiducials, BadFilesGiveTheReason) {
  const auto error = [](const std::string& path) {
    try {
      readFiducials(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(write("a.csv", "name,x,y,z\nA,1,2,3\n")).find("missing column 'label'"), std::string::npos);
  EXPECT_NE(error(write("b.csv", "label,x,y,z\nA,1,two,3\n")).find("line 2: y is not a number"), std::string::npos);
  EXPECT_NE(error(write("c.csv", "label,x,y,z\n")).find("no fiducials"), std::string::npos);
  EXPECT_NE(error(write("d.csv", "label,x,y,z\nA,1,2,3\nA,4,5,6\n")).find("appears twice"), std::string::npos);
  EXPECT_NE(error(write("e.txt", "A,1,2,3\n")).find("unknown fiducial format"), std::string::npos);
  EXPECT_NE(error(write("f.mrk.json", "{\"markups\": []}")).find("no 'markups'"), std::string::npos);
  EXPECT_NE(error(write("g.fcsv", "# CoordinateSystem = LPS\n1,2,3\n")).find("fewer than 12 fields"), std::string::npos);
  EXPECT_NE(error("/nonexistent.csv").find("cannot open"), std::string::npos);
  // `register --targets` with NaN once printed "TRE nan".
  EXPECT_NE(error(write("h.csv", "label,x,y,z\nA,nan,2,3\n")).find("line 2: x is not a number: 'nan'"), std::string::npos);
  EXPECT_NE(error(write("i.csv", "label,x,y,z\nA,1,inf,3\n")).find("line 2: y is not a number: 'inf'"), std::string::npos);
  EXPECT_NE(error(write("j.csv", "label,x,y,z\nA,1,2,1e300\n")).find("fiducial 'A' is not a finite point within 1e+06 mm"),
            std::string::npos);
  EXPECT_NE(error(scratch("").string()).find("is a directory"), std::string::npos);
}

TEST(Fiducials, TheWriterRefusesWhatTheReaderWouldRefuse) {
  // `digitize --out x.txt` once wrote a CSV no reader took, and duplicate labels `register` refused.
  const auto error = [](const std::string& path, const FiducialSet& set) {
    try {
      writeFiducials(path, set);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(scratch("x.txt").string(), sample()).find("unknown fiducial format"), std::string::npos);
  EXPECT_FALSE(fs::exists(scratch("x.txt")));
  FiducialSet twice = sample();
  twice.labels[2] = "F1";
  EXPECT_NE(error(scratch("twice.csv").string(), twice).find("label 'F1' appears twice"), std::string::npos);
  FiducialSet comma = sample();
  comma.labels[0] = "left,upper";
  EXPECT_NE(error(scratch("comma.csv").string(), comma).find("holds a comma"), std::string::npos);
  EXPECT_EQ(error(scratch("comma.mrk.json").string(), comma), "");  // JSON keeps it
  EXPECT_EQ(readFiducials(scratch("comma.mrk.json").string()).labels[0], "left,upper");
}

TEST(Fiducials, KeepsThoseAnotherSetHasAndMovesThemIntoAnotherFrame) {
  const FiducialSet all{{"a", "b", "c"}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const FiducialSet seen{{"c", "a"}, {{9, 9, 9}, {8, 8, 8}}};
  const FiducialSet kept = withLabelsOf(all, seen);
  EXPECT_EQ(kept.labels, (std::vector<std::string>{"a", "c"}));  // in the first set's order, its points
  EXPECT_EQ(kept.points_mm[1], Eigen::Vector3d(0, 0, 1));
  const Eigen::Isometry3d shift(Eigen::Translation3d(10, 0, 0));
  const FiducialSet moved = transformedFiducials(all, shift);
  EXPECT_EQ(moved.labels, all.labels);
  EXPECT_EQ(moved.points_mm[1], Eigen::Vector3d(10, 1, 0));
}
