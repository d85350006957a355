#pragma once
// Binary STL read directly, its identical corners merged with a hash table: CT-derived organ
// surfaces come as binary STL of a million triangles, and assimp's reader with its
// JoinIdenticalVertices step took 3.7 times as long as VTK's vtkSTLReader on them (2.5 s against
// 0.69 s for 1,000,000 triangles). Every other format (ASCII STL included) still goes to assimp.
#include <string>

#include "io/files/triangle_mesh.h"

namespace flexnav {

/// Whether `bytes` are a binary STL: an 80-byte header, a triangle count, 50 bytes per triangle,
/// and nothing else.
bool isBinaryStl(const std::string& bytes);

/// The triangles with their corners merged where bit-identical (-0 taken as 0); throws
/// std::runtime_error "SOURCE: reason" for a non-finite corner or no triangles.
TriangleMesh parseBinaryStl(const std::string& bytes, const std::string& source);

}  // namespace flexnav
