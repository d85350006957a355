/**
 * @class   vtkFlexNavPlanReader
 * @brief   Reads a planned path (the colon midline JSON, 3D Slicer curve markups .mrk.json, or an
 *          x,y,z CSV) as one polyline with the point array PlanArc (mm from the plan's start).
 *
 * CanReadFile() looks at the content, so that ParaView's File > Open offers this reader for a
 * .json or .csv only when it holds a plan (its reader hints claim every .json and .csv).
 */
#ifndef vtkFlexNavPlanReader_h
#define vtkFlexNavPlanReader_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FLEXNAVVTK_EXPORT vtkFlexNavPlanReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavPlanReader* New();
  vtkTypeMacro(vtkFlexNavPlanReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The plan file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when `name` is a plan this reader reads (a midline JSON, a curve markup, x,y,z columns), else 0.
  int CanReadFile(const char* name);

protected:
  vtkFlexNavPlanReader();
  ~vtkFlexNavPlanReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkFlexNavPlanReader(const vtkFlexNavPlanReader&) = delete;
  void operator=(const vtkFlexNavPlanReader&) = delete;
};

#endif
