#pragma once
// Triangle meshes read with assimp (STL, OBJ, PLY, glTF, ...), all parts merged, units kept.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<unsigned, 3>> triangles;
  int parts = 0;

  Eigen::Vector3f boundsMin() const;
  Eigen::Vector3f boundsMax() const;
};

/// Throws std::runtime_error "FILE: reason" when assimp cannot read it or it has no triangles.
TriangleMesh readTriangleMesh(const std::string& path);

}  // namespace flexnav
