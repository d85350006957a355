/**
 * @class   vtkFlexNavMeshReader
 * @brief   Reads organ and body meshes (STL, OBJ, PLY, glTF and whatever else assimp reads)
 *          into one vtkPolyData of triangles, in the file's units (mm for CT-derived models).
 *
 * Reading is FlexNav's io layer (assimp); this class only copies the result into VTK.
 */
#ifndef vtkFlexNavMeshReader_h
#define vtkFlexNavMeshReader_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FLEXNAVVTK_EXPORT vtkFlexNavMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavMeshReader* New();
  vtkTypeMacro(vtkFlexNavMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkFlexNavMeshReader();
  ~vtkFlexNavMeshReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkFlexNavMeshReader(const vtkFlexNavMeshReader&) = delete;
  void operator=(const vtkFlexNavMeshReader&) = delete;
};

#endif
