#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/files/path_json.h"
#include "io/files/triangle_mesh.h"

using namespace flexnav;

namespace {
const std::string kAnatomy = std::string(FLEXNAV_SOURCE_DIR) + "/resources/anatomy/EdinGCA_3D_00090/";

std::string writeScratch(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() / ("flexnav_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << content;
  return path.string();
}
}  // namespace

TEST(PathJson, TheColonMidline) {
  const Polyline p = readPathJson(kAnatomy + "large_intestine_path.json");
  ASSERT_EQ(p.size(), 1375u);
  EXPECT_NEAR(p.front().x(), 262.733, 1e-9);
}

TEST(PathJson, BadFilesAreRefused) {
  EXPECT_THROW(readPathJson("/nonexistent.json"), std::runtime_error);
  EXPECT_THROW(readPathJson(writeScratch("a.json", "{\"n\": 0}")), std::runtime_error);
  EXPECT_THROW(readPathJson(writeScratch("b.json", "{\"points\": [[1,2,3]]}")), std::runtime_error);
  EXPECT_THROW(readPathJson(writeScratch("c.json", "{\"points\": [[1,2],[3,4]]}")), std::runtime_error);
  EXPECT_THROW(readPathJson(writeScratch("d.json", "not json")), std::runtime_error);
}

TEST(PlannedPath, FromSlicerCurveMarkupsFromCsvAndFromFlexNavsJson) {
  const std::string curve = writeScratch("plan.mrk.json",
      R"({"markups": [{"type": "Curve", "coordinateSystem": "LPS", "controlPoints": [)"
      R"({"label": "rectum", "position": [0, 0, 0]}, {"position": [100, 0, 0]}, {"position": [100, 50, 0]}]}]})");
  const Polyline from_curve = readPlannedPath(curve);
  ASSERT_EQ(from_curve.size(), 3u);
  EXPECT_EQ(from_curve[2], Eigen::Vector3d(100, 50, 0));
  const Polyline from_csv = readPlannedPath(writeScratch("plan.csv", "# planned\nx,y,z,label\n0,0,0,a\n100,0,0,b\n"));
  ASSERT_EQ(from_csv.size(), 2u);
  EXPECT_EQ(from_csv[1], Eigen::Vector3d(100, 0, 0));
  EXPECT_EQ(readPlannedPath(kAnatomy + "large_intestine_path.json").size(), 1375u);
  const auto error = [](const std::string& path) {
    try {
      readPlannedPath(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(writeScratch("f.mrk.json", R"({"markups": [{"type": "Fiducial", "controlPoints": []}]})"))
                .find("f.mrk.json: the markup is a Fiducial, not a Curve"), std::string::npos);
  EXPECT_NE(error(writeScratch("g.csv", "x,y,z\n1,2,3\n")).find("g.csv: a path needs at least 2 points"), std::string::npos);
  EXPECT_NE(error(writeScratch("h.csv", "x,y\n1,2\n")).find("missing column(s) z"), std::string::npos);
  EXPECT_NE(error(writeScratch("i.csv", "x,y,z\n1,2,nan\n3,4,5\n")).find("a point is not finite"), std::string::npos);
}

TEST(PlannedPath, WrittenInEachKindReadsBackAsItWas) {
  const Polyline midline = readPathJson(kAnatomy + "large_intestine_path.json");
  for (const std::string name : {"w.mrk.json", "w.csv", "w.json"}) {
    const std::string path = writeScratch(name, "");
    writePlannedPath(path, midline);
    const Polyline back = readPlannedPath(path);
    ASSERT_EQ(back.size(), midline.size()) << name;
    double worst = 0.0;
    for (size_t i = 0; i < back.size(); ++i) worst = std::max(worst, (back[i] - midline[i]).norm());
    EXPECT_LT(worst, 1e-3) << name << ": mm (the CSV keeps 4 decimals)";
  }
}

TEST(PlannedPath, APathThatIsNoPathIsNotWritten) {
  const std::string path = (std::filesystem::temp_directory_path() / "flexnav_never.mrk.json").string();
  std::filesystem::remove(path);
  EXPECT_THROW(writePlannedPath(path, {{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(writePlannedPath(path, {{0, 0, 0}, {NAN, 0, 0}}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(TriangleMesh, TheColonSurfaceThroughAssimp) {
  const TriangleMesh m = readTriangleMesh(kAnatomy + "large_intestine_20k.stl");
  EXPECT_EQ(m.triangles.size(), 20000u);
  EXPECT_EQ(m.parts, 1);
  // Joined vertices: a closed surface has about half as many points as triangles.
  EXPECT_LT(m.points.size(), 12000u);
  const Eigen::Vector3f lo = m.boundsMin(), hi = m.boundsMax();
  EXPECT_GT((hi - lo).minCoeff(), 50.0f);   // mm: a colon is a big organ
  EXPECT_LT((hi - lo).maxCoeff(), 400.0f);
}

TEST(TriangleMesh, NotAMeshIsRefused) {
  EXPECT_THROW(readTriangleMesh("/nonexistent.stl"), std::runtime_error);
  EXPECT_THROW(readTriangleMesh(writeScratch("e.stl", "")), std::runtime_error);
  EXPECT_THROW(readTriangleMesh(writeScratch("f.obj", "this is not a mesh\n")), std::runtime_error);
}

TEST(TriangleMesh, ANonFiniteVertexIsRefused) {
  // `mesh-info` once reported bounds with min > max for a NaN vertex.
  try {
    readTriangleMesh(writeScratch("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 1 is not a finite point"), std::string::npos) << e.what();
  }
}

TEST(TriangleMesh, APlyHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeReading) {
  // 75 bytes claiming 1e9 vertices once grew to 11.8 GB inside assimp.
  const std::string huge = writeScratch("huge.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nend_header\n");
  try {
    readTriangleMesh(huge);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the PLY header claims 1000000000 elements, more than its"), std::string::npos) << e.what();
  }
  // A small honest PLY still reads.
  const std::string ok = writeScratch("ok.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const TriangleMesh mesh = readTriangleMesh(ok);
  EXPECT_EQ(mesh.points.size(), 3u);
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(TriangleMesh, BinaryStlIsReadDirectlyWithItsCornersMerged) {
  // Two triangles sharing an edge, one corner given as -0: 4 corners, as VTK's reader merges them.
  std::string stl(80, ' ');
  const std::uint32_t count = 2;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  const auto triangle = [&](std::array<float, 9> corners) {
    const float normal[3] = {0, 0, 1};
    stl.append(reinterpret_cast<const char*>(normal), 12);
    stl.append(reinterpret_cast<const char*>(corners.data()), 36);
    stl.append(2, '\0');
  };
  triangle({0, 0, 0, 1, 0, 0, 1, 1, 0});
  triangle({-0.0f, 0, 0, 1, 1, 0, 0, 1, 0});
  const TriangleMesh mesh = readTriangleMesh(writeScratch("two.stl", stl));
  EXPECT_EQ(mesh.points.size(), 4u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1][0], mesh.triangles[0][0]);
  EXPECT_EQ(mesh.triangles[1][1], mesh.triangles[0][2]);
  std::string nan_corner = stl;
  const float nan = std::nanf("");
  std::memcpy(&nan_corner[84 + 12], &nan, 4);
  try {
    readTriangleMesh(writeScratch("nan.stl", nan_corner));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 1 has a corner that is not a finite point"), std::string::npos) << e.what();
  }
}
