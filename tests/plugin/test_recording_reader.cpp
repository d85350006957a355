// The recording reader and the transform filter on the sample recording: a recording whose tail is
// cut or damaged warns once per file with what was read; one that carries its registration says it
// is placed in the model (GetPlacedInModel, field data), and the transform filter does not place it
// there a second time (one warning, the input passed through) but still applies other transforms.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include "io/recording/recording.h"
#include "vtkFlexNavRecordingReader.h"
#include "vtkFlexNavTransformFilter.h"

namespace {

namespace fs = std::filesystem;
const std::string kSample = std::string(FLEXNAV_SOURCE_DIR) + "/resources/recordings/virtual_colonoscope_1.5s.fnrec";

fs::path scratchFolder() { return fs::temp_directory_path() / ("flexnav_reader_" + std::to_string(::getpid())); }

std::string scratch(const std::string& name) {
  fs::create_directories(scratchFolder());
  return (scratchFolder() / name).string();
}

struct RemoveScratch {
  ~RemoveScratch() { fs::remove_all(scratchFolder()); }
} remove_scratch;

// The warnings an object gives while the collector lives.
class Warnings {
 public:
  explicit Warnings(vtkObject* object) {
    callback_->SetCallback(&Warnings::take);
    callback_->SetClientData(this);
    object->AddObserver(vtkCommand::WarningEvent, callback_);
  }
  std::vector<std::string> texts;

 private:
  static void take(vtkObject*, unsigned long, void* self, void* text) {
    static_cast<Warnings*>(self)->texts.emplace_back(static_cast<const char*>(text));
  }
  vtkNew<vtkCallbackCommand> callback_;
};

// The frames a reader finds in `path`, and the stream time of its last one at the sample's 100 Hz.
std::string framesReadText(const std::string& path) {
  flexnav::RecordingReader reader(path);
  flexnav::DecodedFrame frame;
  int frames = 0;
  while (reader.nextFrame(frame)) ++frames;
  char text[64];
  std::snprintf(text, sizeof text, "%d frames read, to %.1f s", frames, (frames - 1) * 0.01);
  return text;
}

flexnav::RecordingTail tailOf(const std::string& path) {
  flexnav::RecordingReader reader(path);
  flexnav::DecodedFrame frame;
  while (reader.nextFrame(frame)) {
  }
  return reader.tail();
}

vtkNew<vtkFlexNavRecordingReader> readerOf(const std::string& path) {
  vtkNew<vtkFlexNavRecordingReader> reader;
  reader->SetCradleSeconds(0.0);
  reader->SetFileName(path.c_str());
  return reader;
}

// The sample written again with `to_model` as its registration.
std::string placedCopy(const std::string& name, const flexnav::NamedTransform& to_model) {
  const std::string path = scratch(name);
  flexnav::RecordingReader in(kSample);
  flexnav::RecordingHeader header = in.header();
  header.shapes_to_model = to_model;
  flexnav::RecordingWriter out(path, header);
  flexnav::DecodedFrame frame;
  std::uint64_t received_unix_us = 0;
  while (in.nextFrame(frame, &received_unix_us)) out.addFrame(frame, received_unix_us);
  return path;
}

// 90 deg about z, then +100 mm in x.
flexnav::NamedTransform trackerToModel() {
  flexnav::NamedTransform t{"TrackerToModel", Eigen::Matrix4d::Identity()};
  t.matrix.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  t.matrix(0, 3) = 100.0;
  return t;
}

std::string transformFile(const std::string& name, const std::string& json_name, const Eigen::Matrix4d& m) {
  const std::string path = scratch(name);
  std::ofstream out(path);
  out << "{" << (json_name.empty() ? "" : "\"name\": \"" + json_name + "\", ") << "\"matrix\": [";
  for (int r = 0; r < 4; ++r)
    out << (r ? ", " : "") << "[" << m(r, 0) << ", " << m(r, 1) << ", " << m(r, 2) << ", " << m(r, 3) << "]";
  out << "]}";
  return path;
}

int placedInModel(vtkPolyData* data) {
  vtkIntArray* placed = vtkIntArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("PlacedInModel"));
  return placed ? placed->GetValue(0) : -1;
}

TEST(RecordingReader, ACutTailWarnsOncePerFileWithWhatWasRead) {
  const std::string cut = scratch("cut.fnrec");
  fs::copy_file(kSample, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) - 1000);  // within a frame record: what a crash leaves
  ASSERT_EQ(tailOf(cut), flexnav::RecordingTail::kTruncated);
  vtkNew<vtkFlexNavRecordingReader> reader = readerOf(cut);
  Warnings warnings(reader);
  reader->Update();
  ASSERT_EQ(warnings.texts.size(), 1u);
  const std::string& text = warnings.texts[0];
  EXPECT_NE(text.find(cut + ": its tail is cut"), std::string::npos) << text;
  EXPECT_NE(text.find(framesReadText(cut) + "; what followed is lost"), std::string::npos) << text;
  const int steps = reader->GetNumberOfTimeSteps();
  EXPECT_GT(steps, 10);
  reader->SetEveryMilliseconds(50.0);  // read again with other properties: not told again
  reader->Update();
  EXPECT_GT(reader->GetNumberOfTimeSteps(), steps);
  EXPECT_EQ(warnings.texts.size(), 1u);
}

TEST(RecordingReader, ADamagedTailWarnsAndACompleteRecordingDoesNot) {
  const std::string damaged = scratch("damaged.fnrec");
  fs::copy_file(kSample, damaged, fs::copy_options::overwrite_existing);
  std::ofstream(damaged, std::ios::app | std::ios::binary) << std::string(300, 'x');
  ASSERT_EQ(tailOf(damaged), flexnav::RecordingTail::kDamaged);
  vtkNew<vtkFlexNavRecordingReader> reader = readerOf(damaged);
  Warnings warnings(reader);
  reader->Update();
  ASSERT_EQ(warnings.texts.size(), 1u);
  EXPECT_NE(warnings.texts[0].find("its tail is damaged"), std::string::npos) << warnings.texts[0];
  EXPECT_NE(warnings.texts[0].find("150 frames read, to 1.5 s; what followed is lost"), std::string::npos) << warnings.texts[0];
  vtkNew<vtkFlexNavRecordingReader> sound = readerOf(kSample);
  Warnings none(sound);
  sound->Update();
  EXPECT_TRUE(none.texts.empty()) << none.texts.front();
}

TEST(RecordingReader, ARecordingWithItsRegistrationSaysItIsPlacedInTheModel) {
  vtkNew<vtkFlexNavRecordingReader> placed = readerOf(placedCopy("placed.fnrec", trackerToModel()));
  placed->Update();
  EXPECT_EQ(placed->GetPlacedInModel(), 1);
  EXPECT_STREQ(placed->GetPlacedInModelBy(), "TrackerToModel");
  EXPECT_EQ(placedInModel(placed->GetOutput()), 1);
  vtkStringArray* by = vtkStringArray::SafeDownCast(placed->GetOutput()->GetFieldData()->GetAbstractArray("PlacedInModelBy"));
  ASSERT_NE(by, nullptr);
  EXPECT_EQ(by->GetValue(0), "TrackerToModel");
  vtkNew<vtkFlexNavRecordingReader> plain = readerOf(kSample);
  plain->Update();
  EXPECT_EQ(plain->GetPlacedInModel(), 0);
  EXPECT_STREQ(plain->GetPlacedInModelBy(), "");
  EXPECT_EQ(placedInModel(plain->GetOutput()), 0);
}

TEST(TransformFilter, DoesNotPlaceWhatItsRecordingPlacedInTheModelAgain) {
  const flexnav::NamedTransform to_model = trackerToModel();
  vtkNew<vtkFlexNavRecordingReader> placed = readerOf(placedCopy("placed_again.fnrec", to_model));
  vtkNew<vtkFlexNavTransformFilter> filter;
  filter->SetInputConnection(placed->GetOutputPort());
  Warnings warnings(filter);
  placed->Update();
  const double* tip = placed->GetOutput()->GetPoint(160);
  const double in_model[3] = {tip[0], tip[1], tip[2]};
  // The recording's own file, the same matrix unnamed (as `register` writes it), and another
  // transform into the model: each would place it twice.
  Eigen::Matrix4d other = Eigen::Matrix4d::Identity();
  other(2, 3) = 50.0;
  const std::vector<std::string> again = {transformFile("own.json", "TrackerToModel", to_model.matrix),
                                          transformFile("unnamed.json", "", to_model.matrix),
                                          transformFile("instrument.json", "InstrumentToModel", other)};
  for (size_t k = 0; k < again.size(); ++k) {
    filter->SetTransformFile(again[k].c_str());
    filter->Update();
    ASSERT_EQ(warnings.texts.size(), k + 1) << again[k];
    EXPECT_NE(warnings.texts[k].find(again[k] + ": the input is already placed in the model by its recording's TrackerToModel, "
                                     "and this transform would place it there a second time, so the input passes through unchanged."),
              std::string::npos) << warnings.texts[k];
    const double* out = filter->GetOutput()->GetPoint(160);
    EXPECT_EQ(std::vector<double>(out, out + 3), std::vector<double>(in_model, in_model + 3)) << again[k];
  }
  filter->Modified();  // the same file again: told once
  filter->Update();
  EXPECT_EQ(warnings.texts.size(), again.size());
  // Its inverse takes the recording back out of the model: applied, and no longer placed.
  filter->SetTransformFile(again[0].c_str());
  filter->InvertOn();
  filter->Update();
  EXPECT_EQ(warnings.texts.size(), again.size());
  const Eigen::Vector3d back = to_model.matrix.inverse().topLeftCorner<3, 3>() * Eigen::Vector3d(in_model) +
                               to_model.matrix.inverse().topRightCorner<3, 1>();
  const double* out = filter->GetOutput()->GetPoint(160);
  EXPECT_LT((Eigen::Vector3d(out) - back).norm(), 1e-4);
  EXPECT_EQ(placedInModel(filter->GetOutput()), 0);
  // A recording without a registration is placed by the same file as always.
  vtkNew<vtkFlexNavRecordingReader> plain = readerOf(kSample);
  filter->SetInputConnection(plain->GetOutputPort());
  filter->InvertOff();
  filter->Update();
  EXPECT_EQ(warnings.texts.size(), again.size());
  plain->Update();
  const double* before = plain->GetOutput()->GetPoint(160);
  const Eigen::Vector3d moved = to_model.matrix.topLeftCorner<3, 3>() * Eigen::Vector3d(before) + to_model.matrix.topRightCorner<3, 1>();
  EXPECT_LT((Eigen::Vector3d(filter->GetOutput()->GetPoint(160)) - moved).norm(), 1e-4);
}

}  // namespace
