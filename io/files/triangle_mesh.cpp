#include "io/files/triangle_mesh.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "io/files/binary_stl.h"
#include "io/files/input_paths.h"
#include "io/files/text_format.h"

namespace flexnav {

Eigen::Vector3f TriangleMesh::boundsMin() const {
  Eigen::Vector3f m = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const auto& p : points) m = m.cwiseMin(p);
  return m;
}

Eigen::Vector3f TriangleMesh::boundsMax() const {
  Eigen::Vector3f m = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const auto& p : points) m = m.cwiseMax(p);
  return m;
}

namespace {

// A PLY header states its element counts and assimp allocates for them before reading: a 75-byte
// file claiming 1e9 vertices once grew to 11.8 GB. Every element takes at least a byte.
void checkPlyCounts(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff bytes = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  in.seekg(0);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return;
  double elements = 0.0;
  while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
    std::istringstream words(line);
    std::string keyword, name;
    double count = 0.0;
    if (words >> keyword >> name >> count && keyword == "element") elements += std::max(count, 0.0);
  }
  if (elements > static_cast<double>(bytes))
    throw std::runtime_error(path + ": the PLY header claims " + std::to_string(static_cast<long long>(elements)) +
                             " elements, more than its " + std::to_string(bytes) + " bytes can hold");
}

}  // namespace

TriangleMesh readTriangleMesh(const std::string& path) {
  if (endsWith(path, ".stl") || endsWith(path, ".STL")) {
    const std::string bytes = fileText(path, "mesh");
    if (isBinaryStl(bytes)) return parseBinaryStl(bytes, path);
  }
  checkPlyCounts(path);
  noteInput(path);
  Assimp::Importer importer;
  // STL stores each triangle's corners separately, with face normals: drop the normals so that
  // identical corners can be joined into one connected surface.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw std::runtime_error(path + ": cannot read mesh (" + importer.GetErrorString() + ")");
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const unsigned offset = static_cast<unsigned>(mesh.points.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      mesh.points.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
      if (!mesh.points.back().allFinite())  // would make every bound and distance NaN
        throw std::runtime_error(path + ": vertex " + std::to_string(mesh.points.size()) + " is not a finite point");
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices == 3)
        mesh.triangles.push_back({offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
    ++mesh.parts;
  }
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": mesh has no triangles");
  return mesh;
}

}  // namespace flexnav
