#include "vtkFlexNavRecordingReader.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "FlexNavShapePolyData.h"
#include "FlexNavTransform.h"
#include "core/shape/look_ahead_tracker.h"
#include "io/offline/recording_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

class vtkFlexNavRecordingReader::vtkInternals
{
public:
  std::optional<flexnav::RecordingShapes> Shapes;
  std::vector<double> Times;       // s, one per shape
  std::vector<double> SensorArcs;  // mm
  std::string LoadedWith;          // the properties the shapes were made with
  std::string FailedWith;          // the properties that failed last (reported once)
  std::string WarnedOf;            // the file whose losses were told

  // The shape nearest `t` (s).
  std::size_t Nearest(double t) const
  {
    const auto after = std::lower_bound(this->Times.begin(), this->Times.end(), t);
    if (after == this->Times.begin())
    {
      return 0;
    }
    if (after == this->Times.end())
    {
      return this->Times.size() - 1;
    }
    const auto before = after - 1;
    return static_cast<std::size_t>((t - *before <= *after - t ? before : after) - this->Times.begin());
  }
};

vtkStandardNewMacro(vtkFlexNavRecordingReader);

vtkFlexNavRecordingReader::vtkFlexNavRecordingReader()
  : EveryMilliseconds(100.0)
  , CradleSeconds(3.0)
  , LookAheadSeconds(flexnav::kReplayLookAhead_s)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkFlexNavRecordingReader::~vtkFlexNavRecordingReader()
{
  delete this->Internals;
}

std::string vtkFlexNavRecordingReader::LoadKey() const
{
  return this->FileName + '\n' + this->InstrumentFile + '\n' + this->CalibrationFile + '\n' +
    std::to_string(this->EveryMilliseconds) + '\n' + std::to_string(this->CradleSeconds) + '\n' +
    std::to_string(this->LookAheadSeconds);
}

int vtkFlexNavRecordingReader::GetNumberOfTimeSteps()
{
  return static_cast<int>(this->Internals->Times.size());
}

// Runs the pipeline over the recording once per set of properties.
bool vtkFlexNavRecordingReader::Load()
{
  vtkInternals& in = *this->Internals;
  if (in.Shapes && in.LoadedWith == this->LoadKey())
  {
    return true;
  }
  if (!in.Shapes && in.FailedWith == this->LoadKey())
  {
    return false;
  }
  in.Shapes.reset();
  in.Times.clear();
  in.LoadedWith.clear();
  try
  {
    flexnav::RecordingShapeOptions options;
    options.instrument_path = this->InstrumentFile;
    options.calibration_path = this->CalibrationFile;
    options.settings.every_s = this->EveryMilliseconds / 1000.0;
    options.settings.cradle_s = this->CradleSeconds;
    options.settings.look_ahead_s = this->LookAheadSeconds;
    options.settings.cradle_if_rested = true;
    if (this->FileName.empty())
    {
      throw std::runtime_error("no FileName given");
    }
    flexnav::RecordingShapes shapes = flexnav::shapesOfRecording(this->FileName, options);
    if (shapes.shapes.empty())
    {
      throw std::runtime_error(this->FileName + ": no shape could be made (the recording ends in the cradle time)");
    }
    in.SensorArcs = shapes.sensor_arcs_mm;
    for (const auto& shape : shapes.shapes)
    {
      in.Times.push_back(shape.t_s);
    }
    in.Shapes = std::move(shapes);
    this->WarnOfLosses();
  }
  catch (const std::exception& e)
  {
    in.Times.clear();
    in.FailedWith = this->LoadKey();
    vtkErrorMacro(<< e.what());
    return false;
  }
  in.FailedWith.clear();
  in.LoadedWith = this->LoadKey();
  return true;
}

// Once per file (not again for other properties): a damaged recording's skipped spans and a cut
// or damaged tail, with how much was read.
void vtkFlexNavRecordingReader::WarnOfLosses()
{
  const flexnav::RecordingShapes& shapes = *this->Internals->Shapes;
  const bool tail_lost = shapes.tail != flexnav::RecordingTail::kComplete;
  if ((shapes.damage.spans == 0 && !tail_lost) || this->Internals->WarnedOf == this->FileName)
  {
    return;
  }
  this->Internals->WarnedOf = this->FileName;
  std::string losses = shapes.damage.spans ? flexnav::damageSummary(shapes.damage) + ", the frames there lost" : "";
  if (tail_lost)
  {
    losses += std::string(losses.empty() ? "" : "; ") +
      (shapes.tail == flexnav::RecordingTail::kTruncated
          ? "its tail is cut (its last record ends short, as a crash while writing leaves it)"
          : "its tail is damaged (the bytes after its last sound record are no record)");
  }
  char read[96];
  std::snprintf(read, sizeof read, ": %llu frames read, to %.1f s", static_cast<unsigned long long>(shapes.frames),
    shapes.last_frame_s);
  vtkWarningMacro(<< this->FileName << ": " << losses << read << (tail_lost ? "; what followed is lost" : ""));
}

int vtkFlexNavRecordingReader::GetPlacedInModel()
{
  return this->Internals->Shapes && this->Internals->Shapes->shapes_to_model ? 1 : 0;
}

const char* vtkFlexNavRecordingReader::GetPlacedInModelBy()
{
  return this->GetPlacedInModel() ? this->Internals->Shapes->shapes_to_model->name.c_str() : "";
}

int vtkFlexNavRecordingReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (!this->Load())
  {
    return 0;
  }
  const std::vector<double>& times = this->Internals->Times;
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkFlexNavRecordingReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->Load())
  {
    return 0;
  }
  const vtkInternals& in = *this->Internals;
  const double wanted = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : in.Times.front();
  const std::size_t index = in.Nearest(wanted);
  const flexnav::TimedShape& shape = in.Shapes->shapes[index];
  flexnav::ShapeToPolyData(shape.shape, in.SensorArcs, output);
  if (in.Shapes->shapes_to_model)  // recorded with its registration: drawn in the model's frame
  {
    vtkNew<vtkPolyData> shape;
    shape->ShallowCopy(output);
    flexnav::MoveByTransform(*in.Shapes->shapes_to_model, shape, output);
  }
  flexnav::AddPlacement(in.Shapes->shapes_to_model, output);
  flexnav::ShapeCounts counts{ in.Shapes->stats, 0, 0, in.Shapes->sequences[index], shape.t_s };
  flexnav::AddShapeCounts(counts, output);
  flexnav::AddShapeQuality(shape.quality, output);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), shape.t_s);
  return 1;
}

void vtkFlexNavRecordingReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "InstrumentFile: " << this->InstrumentFile << "\n";
  os << indent << "CalibrationFile: " << this->CalibrationFile << "\n";
  os << indent << "EveryMilliseconds: " << this->EveryMilliseconds << "\n";
  os << indent << "CradleSeconds: " << this->CradleSeconds << "\n";
  os << indent << "LookAheadSeconds: " << this->LookAheadSeconds << "\n";
  os << indent << "PlacedInModel: " << this->GetPlacedInModel() << " " << this->GetPlacedInModelBy() << "\n";
}
