#include "vtkFlexNavMeshReader.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "FlexNavMeshPolyData.h"
#include "io/files/triangle_mesh.h"

#include <stdexcept>

vtkStandardNewMacro(vtkFlexNavMeshReader);

vtkFlexNavMeshReader::vtkFlexNavMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkFlexNavMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  flexnav::TriangleMesh mesh;
  try
  {
    mesh = flexnav::readTriangleMesh(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  output->ShallowCopy(flexnav::MeshPolyData(mesh));
  return 1;
}

void vtkFlexNavMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
