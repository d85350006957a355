/**
 * @class   vtkFlexNavDeviceSource
 * @brief   The instrument's live shape from a device streaming FlexNav frames (a serial port,
 *          a pseudo-terminal, tcp://HOST:PORT): the newest centreline on every update.
 *
 * The device is read, decoded, calibrated and turned into shapes on FlexNav's own thread
 * (io/live/stream_processor.h), outside the VTK pipeline; each RequestData takes the newest state
 * from its bounded queue. The output is one polyline (the centreline, proximal to distal) and
 * the sensors as vertices, with point arrays "ArcLength" (mm) and "IsSensor", and field data
 * "Frames", "CrcErrors", "DroppedFrames", "OutOfOrder", "Resyncs", "StatesDropped",
 * "Reconnects" (the device reopened, after it went away or because a property changed),
 * "Sequence" and "TimeSeconds". The thread starts at the first RequestData (or Connect()) and
 * stops in Disconnect() or the destructor; changing any property (BaseAddress too) reconnects.
 * GetNeedsUpdate() lets ParaView's live-source hint refresh it when a new state waits.
 */
#ifndef vtkFlexNavDeviceSource_h
#define vtkFlexNavDeviceSource_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FLEXNAVVTK_EXPORT vtkFlexNavDeviceSource : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavDeviceSource* New();
  vtkTypeMacro(vtkFlexNavDeviceSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The device address: a serial port or pty PATH[?baud=N], tcp://HOST:PORT, or a recording
  /// played back, replay:FILE[?speed=S].
  vtkSetStdStringFromCharMacro(Device);
  vtkGetCharFromStdStringMacro(Device);
  ///@}

  ///@{
  /// The instrument config (JSON): sensor arcs, mounting, base pose, raw-count scale; empty on a
  /// replay:FILE device: the recording's own.
  vtkSetStdStringFromCharMacro(InstrumentFile);
  vtkGetCharFromStdStringMacro(InstrumentFile);
  ///@}

  ///@{
  /// The chain calibration (JSON from `flexnav calibrate --chain`); empty: none (on a replay:FILE
  /// device: the recording's, if it has one).
  vtkSetStdStringFromCharMacro(CalibrationFile);
  vtkGetCharFromStdStringMacro(CalibrationFile);
  ///@}

  ///@{
  /// Also record the stream to this FlexNav recording (.fnrec); empty: no recording.
  vtkSetStdStringFromCharMacro(RecordFile);
  vtkGetCharFromStdStringMacro(RecordFile);
  ///@}

  ///@{
  /// The instrument's base tracked by an OpenIGTLink server, HOST:PORT:NAME (PlusServer's
  /// BaseToTracker, say); empty (the default): the base stays at the instrument's pose.
  vtkSetStdStringFromCharMacro(BaseAddress);
  vtkGetCharFromStdStringMacro(BaseAddress);
  ///@}

  ///@{
  /// One shape every this many ms of the device clock; 0 (the default): one per frame.
  vtkSetClampMacro(EveryMilliseconds, double, 0.0, 1e4);
  vtkGetMacro(EveryMilliseconds, double);
  ///@}

  ///@{
  /// The instrument rests straight in its cradle for this long at the start (default 3 s);
  /// 0: no cradle reference (a virtual device, whose sensors sit at the base orientation).
  vtkSetClampMacro(CradleSeconds, double, 0.0, 600.0);
  vtkGetMacro(CradleSeconds, double);
  ///@}

  ///@{
  /// Reopen a device that went away, with back-off (default on).
  vtkSetMacro(Reconnect, vtkTypeBool);
  vtkGetMacro(Reconnect, vtkTypeBool);
  vtkBooleanMacro(Reconnect, vtkTypeBool);
  ///@}

  /// Starts the processing thread with the current properties (again, if they changed);
  /// false, with an error, on a bad device address or instrument file.
  bool Connect();
  /// Stops the processing thread (and finishes the recording).
  void Disconnect();
  bool IsConnected();

  /// True when a state newer than the last output waits (it also marks this source modified),
  /// so that ParaView's live source refresh updates it.
  bool GetNeedsUpdate();
  /// Waits at most `timeoutSeconds` for a state newer than the last output; true (and modified)
  /// when one came. For programs that drive the source themselves.
  bool WaitForNewState(double timeoutSeconds);
  /// Marks the source modified, so that the next update shows the newest state and counts
  /// (ParaView's "Refresh" button, and scripts).
  void Refresh();
  /// Newer whenever a new state waits: a plain update (pvpython's UpdatePipeline()) shows it.
  vtkMTimeType GetMTime() override;

protected:
  vtkFlexNavDeviceSource();
  ~vtkFlexNavDeviceSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string Device;
  std::string InstrumentFile;
  std::string CalibrationFile;
  std::string RecordFile;
  std::string BaseAddress;
  double EveryMilliseconds;
  double CradleSeconds;
  vtkTypeBool Reconnect;

private:
  vtkFlexNavDeviceSource(const vtkFlexNavDeviceSource&) = delete;
  void operator=(const vtkFlexNavDeviceSource&) = delete;

  std::string ConnectionKey() const;
  class vtkInternals;
  vtkInternals* Internals;
};

#endif
