#include "io/files/stl_writer.h"

#include <memory>
#include <stdexcept>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "io/files/atomic_file.h"

namespace flexnav {

namespace {

// One mesh under the root node: what assimp's STL exporter walks. The scene owns what it points at.
std::unique_ptr<aiScene> sceneOf(const TriangleMesh& mesh) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  auto* m = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1]{m};
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.points.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) m->mVertices[i] = {mesh.points[i].x(), mesh.points[i].y(), mesh.points[i].z()};
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3]{mesh.triangles[f][0], mesh.triangles[f][1], mesh.triangles[f][2]};
  }
  return scene;
}

}  // namespace

void writeStl(const std::string& path, const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": cannot write the mesh (it has no triangles)");
  for (const auto& t : mesh.triangles)
    for (unsigned corner : t)
      if (corner >= mesh.points.size()) throw std::runtime_error(path + ": cannot write the mesh (a corner index is out of range)");
  Assimp::Exporter exporter;
  const std::unique_ptr<aiScene> scene = sceneOf(mesh);
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "stlb");
  if (!blob) throw std::runtime_error(path + ": cannot write the mesh (" + exporter.GetErrorString() + ")");
  writeFileAtomically(path, std::string(static_cast<const char*>(blob->data), blob->size));
}

}  // namespace flexnav
