#pragma once
// A triangle mesh written as binary STL by assimp's exporter, atomically (a failed write leaves no
// half file): the reader's counterpart (io/files/binary_stl.h), for the demo's colon as the loop
// left it.
#include <string>

#include "io/files/triangle_mesh.h"

namespace flexnav {

/// Throws std::runtime_error "PATH: cannot write the mesh (why)" when it cannot be written.
void writeStl(const std::string& path, const TriangleMesh& mesh);

}  // namespace flexnav
