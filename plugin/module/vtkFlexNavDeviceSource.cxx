#include "vtkFlexNavDeviceSource.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "FlexNavShapePolyData.h"
#include "io/live/stream_processor.h"
#include "io/offline/recording_shapes.h"

#include <memory>
#include <optional>
#include <stdexcept>

class vtkFlexNavDeviceSource::vtkInternals
{
public:
  std::unique_ptr<flexnav::StreamProcessor> Processor;
  std::string ConnectedWith;            // the properties the processor was started with
  std::vector<double> SensorArcs;       // mm, for the sensors' ArcLength
  std::optional<flexnav::LiveState> Last;
  bool ErrorReported = false;
  int Restarts = 0;  // the device reopened because a connection property changed

  // A state newer than Last, if one waits (at most `timeout` s).
  bool TakeNewer(double timeout)
  {
    if (!this->Processor)
    {
      return false;
    }
    std::optional<flexnav::LiveState> state = this->Processor->takeNewest(timeout);
    if (!state)
    {
      return false;
    }
    this->Last = std::move(state);
    return true;
  }
};

vtkStandardNewMacro(vtkFlexNavDeviceSource);

vtkFlexNavDeviceSource::vtkFlexNavDeviceSource()
  : EveryMilliseconds(0.0)
  , CradleSeconds(3.0)
  , Reconnect(1)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkFlexNavDeviceSource::~vtkFlexNavDeviceSource()
{
  this->Disconnect();
  delete this->Internals;
}

// Every property the processor is started with: a change to any of them reconnects.
std::string vtkFlexNavDeviceSource::ConnectionKey() const
{
  return this->Device + '\n' + this->InstrumentFile + '\n' + this->CalibrationFile + '\n' + this->RecordFile + '\n' +
    this->BaseAddress + '\n' + std::to_string(this->EveryMilliseconds) + '\n' + std::to_string(this->CradleSeconds) +
    '\n' + std::to_string(this->Reconnect);
}

bool vtkFlexNavDeviceSource::Connect()
{
  if (this->Internals->Processor && this->Internals->ConnectedWith == this->ConnectionKey())
  {
    return true;
  }
  if (this->Internals->Processor)
  {
    ++this->Internals->Restarts;
  }
  this->Disconnect();
  try
  {
    if (this->Device.empty())
    {
      throw std::runtime_error("no Device address given");
    }
    flexnav::StreamProcessorSettings settings;
    settings.device = this->Device;
    settings.setup = flexnav::deviceShapeSetup(this->Device, this->InstrumentFile, this->CalibrationFile);
    settings.setup.settings.every_s = this->EveryMilliseconds / 1000.0;
    settings.setup.settings.cradle_s = this->CradleSeconds;
    settings.setup.settings.cradle_if_rested = true;
    settings.reconnect = this->Reconnect != 0;
    settings.record_path = this->RecordFile;
    settings.base_address = this->BaseAddress;
    this->Internals->SensorArcs = settings.setup.instrument.sensorArcs_mm();
    this->Internals->Processor = std::make_unique<flexnav::StreamProcessor>(std::move(settings));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
  this->Internals->ConnectedWith = this->ConnectionKey();
  this->Internals->ErrorReported = false;
  return true;
}

void vtkFlexNavDeviceSource::Disconnect()
{
  this->Internals->Processor.reset();
  this->Internals->Last.reset();
  this->Internals->ConnectedWith.clear();
}

bool vtkFlexNavDeviceSource::IsConnected()
{
  return this->Internals->Processor && this->Internals->Processor->counts().running;
}

bool vtkFlexNavDeviceSource::GetNeedsUpdate()
{
  const bool waiting = this->Internals->Processor && this->Internals->Processor->hasNewState();
  if (waiting)
  {
    this->Modified();
  }
  return waiting;
}

bool vtkFlexNavDeviceSource::WaitForNewState(double timeoutSeconds)
{
  if (!this->Internals->TakeNewer(timeoutSeconds))
  {
    return false;
  }
  this->Modified();
  return true;
}

void vtkFlexNavDeviceSource::Refresh()
{
  this->Modified();
}

vtkMTimeType vtkFlexNavDeviceSource::GetMTime()
{
  this->GetNeedsUpdate();
  return this->Superclass::GetMTime();
}

int vtkFlexNavDeviceSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->Connect())
  {
    return 0;
  }
  this->Internals->TakeNewer(0.0);
  const flexnav::StreamProcessorCounts counts = this->Internals->Processor->counts();
  if (!counts.error.empty() && !this->Internals->ErrorReported)
  {
    vtkErrorMacro(<< this->Device << ": " << counts.error);
    this->Internals->ErrorReported = true;
  }
  // Not shown: shapes a newer one pushed out of the queue, and frames that came with a newer one.
  flexnav::ShapeCounts shown{ counts.stats, counts.states_dropped + counts.frames_superseded,
    this->Internals->Restarts + counts.reconnects };
  if (const auto& last = this->Internals->Last)
  {
    flexnav::ShapeToPolyData(last->shape, this->Internals->SensorArcs, output);
    shown.sequence = last->sequence;
    shown.time_s = last->t_s;
    flexnav::AddShapeQuality(last->quality, output);
  }
  flexnav::AddShapeCounts(shown, output);
  return 1;
}

void vtkFlexNavDeviceSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Device: " << this->Device << "\n";
  os << indent << "InstrumentFile: " << this->InstrumentFile << "\n";
  os << indent << "CalibrationFile: " << this->CalibrationFile << "\n";
  os << indent << "RecordFile: " << this->RecordFile << "\n";
  os << indent << "BaseAddress: " << this->BaseAddress << "\n";
  os << indent << "EveryMilliseconds: " << this->EveryMilliseconds << "\n";
  os << indent << "CradleSeconds: " << this->CradleSeconds << "\n";
  os << indent << "Reconnect: " << this->Reconnect << "\n";
}
