#pragma once
// A FlexNav triangle mesh (io/files/triangle_mesh) as VTK polydata: the mesh reader's output, and
// the off-screen renderer's organs, which read the mesh themselves to report a bad file in one line.
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "io/files/triangle_mesh.h"

namespace flexnav
{
/// Float points and triangle cells, in the mesh's order.
vtkSmartPointer<vtkPolyData> MeshPolyData(const TriangleMesh& mesh);
}
