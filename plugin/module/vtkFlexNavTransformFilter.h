/**
 * @class   vtkFlexNavTransformFilter
 * @brief   Moves polydata by a 4x4 transform read from a FlexNav transform file, the JSON that
 *          `flexnav register` and `flexnav frames` write ({"name": "InstrumentToModel",
 *          "matrix": [[4 rows of 4]]}, row-major, From to To), so that the instrument is placed in
 *          the patient's model without typing a matrix.
 *
 * Invert applies the inverse (a ModelToTracker file used to bring tracker data into the model).
 * A file that cannot be read is an error and gives an empty output; an empty input gives an
 * empty output. An input that its recording's registration already placed in the model (field
 * data PlacedInModel = 1: vtkFlexNavRecordingReader) is not placed there again: given the same
 * matrix, or a transform into the model from another frame, the filter warns once and passes the
 * input through unchanged (a warning, not an error: what it outputs is the input where it belongs).
 */
#ifndef vtkFlexNavTransformFilter_h
#define vtkFlexNavTransformFilter_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FLEXNAVVTK_EXPORT vtkFlexNavTransformFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavTransformFilter* New();
  vtkTypeMacro(vtkFlexNavTransformFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The transform JSON (flexnav register / frames --out).
  vtkSetStdStringFromCharMacro(TransformFile);
  vtkGetCharFromStdStringMacro(TransformFile);
  ///@}

  ///@{
  /// Apply the inverse of the file's transform.
  vtkSetMacro(Invert, bool);
  vtkGetMacro(Invert, bool);
  vtkBooleanMacro(Invert, bool);
  ///@}

protected:
  vtkFlexNavTransformFilter() = default;
  ~vtkFlexNavTransformFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string TransformFile;
  bool Invert = false;

private:
  vtkFlexNavTransformFilter(const vtkFlexNavTransformFilter&) = delete;
  void operator=(const vtkFlexNavTransformFilter&) = delete;

  void WarnOfPlacingAgain(const std::string& placed_by);
  std::string WarnedAbout;  // the file, Invert and placement last warned of
};

#endif
