/**
 * @class   vtkFlexNavRecordingReader
 * @brief   Replays a FlexNav recording (.fnrec) as the instrument's shape over time, so that
 *          ParaView's time controls scrub through it.
 *
 * RequestInformation runs the live pipeline over the whole recording once
 * (io/offline/recording_shapes.h) and reports the shapes' times as TIME_STEPS and TIME_RANGE (s from
 * the first frame); RequestData outputs the shape nearest the requested UPDATE_TIME_STEP, in the
 * same form as vtkFlexNavDeviceSource (centreline polyline, sensor vertices, "ArcLength",
 * "IsSensor", the counts as field data). The instrument and calibration come from the files
 * named, else from the recording itself. A recording that carries its registration
 * (InstrumentToModel, or TrackerToModel on a tracked base) is drawn in the model's frame, and says
 * so: GetPlacedInModel() and the field data "PlacedInModel", "PlacedInModelBy" (the registration's
 * name) and "PlacedInModelMatrix" (vtkFlexNavTransformFilter then does not place it again). A
 * damaged recording, or one whose tail is cut, is read as far as it goes, with one warning per
 * file saying what was read and what was lost.
 */
#ifndef vtkFlexNavRecordingReader_h
#define vtkFlexNavRecordingReader_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FLEXNAVVTK_EXPORT vtkFlexNavRecordingReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavRecordingReader* New();
  vtkTypeMacro(vtkFlexNavRecordingReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The recording (from `flexnav record`).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The instrument config; empty: the one stored in the recording.
  vtkSetStdStringFromCharMacro(InstrumentFile);
  vtkGetCharFromStdStringMacro(InstrumentFile);
  ///@}

  ///@{
  /// The chain calibration; empty: the recording's, if it has one.
  vtkSetStdStringFromCharMacro(CalibrationFile);
  vtkGetCharFromStdStringMacro(CalibrationFile);
  ///@}

  ///@{
  /// One shape (one time step) every this many ms (default 100); 0: one per frame.
  vtkSetClampMacro(EveryMilliseconds, double, 0.0, 1e4);
  vtkGetMacro(EveryMilliseconds, double);
  ///@}

  ///@{
  /// The instrument rests straight in its cradle for this long at the start (default 3 s);
  /// 0: no cradle reference.
  vtkSetClampMacro(CradleSeconds, double, 0.0, 600.0);
  vtkGetMacro(CradleSeconds, double);
  ///@}

  ///@{
  /// Each shape also knows the next this many seconds of the recording (default 10, as `flexnav
  /// shape` and the demo's replay): where the sensors went next fills the lumen ahead of the tip,
  /// and the inclination is taken from the replay smoother; 0: as the live view made them.
  vtkSetClampMacro(LookAheadSeconds, double, 0.0, 600.0);
  vtkGetMacro(LookAheadSeconds, double);
  ///@}

  /// The number of shapes (time steps) read; 0 before an update or after an error.
  int GetNumberOfTimeSteps();

  /// 1 when the recording read carries its registration and its shapes are drawn in the model's
  /// frame already; 0 otherwise (also before an update or after an error).
  int GetPlacedInModel();
  /// The name of that registration ("InstrumentToModel", "TrackerToModel"); "" without one.
  const char* GetPlacedInModelBy();

protected:
  vtkFlexNavRecordingReader();
  ~vtkFlexNavRecordingReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string InstrumentFile;
  std::string CalibrationFile;
  double EveryMilliseconds;
  double CradleSeconds;
  double LookAheadSeconds;

private:
  vtkFlexNavRecordingReader(const vtkFlexNavRecordingReader&) = delete;
  void operator=(const vtkFlexNavRecordingReader&) = delete;

  bool Load();
  std::string LoadKey() const;
  void WarnOfLosses();
  class vtkInternals;
  vtkInternals* Internals;
};

#endif
