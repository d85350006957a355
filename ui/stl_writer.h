#pragma once
// A triangle mesh written as binary STL with VTK's writer, atomically (a failed write leaves no
// half file): the demo's colon as the loop left it, for the ParaView state.
#include <string>

#include "io/files/triangle_mesh.h"

namespace flexnav {

/// Throws std::runtime_error "PATH: cannot write the mesh" when it cannot be written.
void writeStl(const std::string& path, const TriangleMesh& mesh);

}  // namespace flexnav
