// The STL writer against the reader beside it: the colon written and read back whole; bad meshes
// and unwritable paths refused with no file left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "io/files/binary_stl.h"
#include "io/files/stl_writer.h"
#include "io/files/triangle_mesh.h"

using namespace flexnav;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flexnav_stl_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string errorOf(const std::string& path, const TriangleMesh& mesh) {
  try {
    writeStl(path, mesh);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StlWriter, TheColonReadsBackWithTheSameCornersAndTriangles) {
  const TriangleMesh colon = readTriangleMesh(std::string(FLEXNAV_SOURCE_DIR) + "/resources/anatomy/EdinGCA_3D_00090/large_intestine_100k.stl");
  const std::string path = scratch("colon.stl").string();
  writeStl(path, colon);
  EXPECT_EQ(std::filesystem::file_size(path), 84u + 50u * colon.triangles.size());
  const TriangleMesh back = readTriangleMesh(path);
  ASSERT_EQ(back.triangles.size(), colon.triangles.size());
  ASSERT_EQ(back.points.size(), colon.points.size());  // the reader merges the corners the writer repeats
  for (size_t t = 0; t < colon.triangles.size(); t += 997)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(back.points[back.triangles[t][k]], colon.points[colon.triangles[t][k]]) << "triangle " << t;
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
}

TEST(StlWriter, RefusesEmptyMeshesBadIndicesAndUnwritablePaths) {
  TriangleMesh mesh;
  EXPECT_NE(errorOf(scratch("empty.stl").string(), mesh).find("no triangles"), std::string::npos);
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 3}};
  EXPECT_NE(errorOf(scratch("bad_index.stl").string(), mesh).find("out of range"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(scratch("bad_index.stl")));
  mesh.triangles = {{0, 1, 2}};
  EXPECT_FALSE(errorOf("/nonexistent_folder/x.stl", mesh).empty());
  writeStl(scratch("one.stl").string(), mesh);
  EXPECT_EQ(readTriangleMesh(scratch("one.stl").string()).triangles.size(), 1u);
}
