#include "ui/stl_writer.h"

#include <filesystem>
#include <stdexcept>

#include <vtkNew.h>
#include <vtkSTLWriter.h>

#include "FlexNavMeshPolyData.h"

namespace flexnav {

void writeStl(const std::string& path, const TriangleMesh& mesh) {
  const std::string part = path + ".part";
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputData(MeshPolyData(mesh));
  writer->SetFileName(part.c_str());
  writer->SetFileTypeToBinary();
  std::error_code ignored;
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    std::filesystem::remove(part, ignored);
    throw std::runtime_error(path + ": cannot write the mesh");
  }
  std::filesystem::rename(part, path);
}

}  // namespace flexnav
