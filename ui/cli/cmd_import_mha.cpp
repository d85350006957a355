// flexnav import-mha: a PLUS sequence file's tool track (a tracked base, say, as PlusServer
// records an optical tracker) as FlexNav's pose CSV, which shape --base and render --base read.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/plus_sequence.h"
#include "io/files/plus_track.h"
#include "io/files/pose_csv.h"
#include "io/files/text_format.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

struct ImportOptions {
  std::string input, transform, out;
};

nlohmann::json transformsFound(const PlusSequence& s) {
  nlohmann::json found = nlohmann::json::object();
  for (const auto& [name, track] : s.transforms) found[name + "Transform"] = {{"frames", track.size()}, {"ok", plusFramesOk(s, name)}};
  return found;
}

// "BaseToTracker, Sensor00ToTracker, ... (33 transforms)": a line, however many the file has.
std::string namesOf(const PlusSequence& s) {
  std::string names;
  size_t listed = 0;
  for (const auto& [name, track] : s.transforms)
    if (listed++ < 4) names += (names.empty() ? "" : ", ") + quotable(name);
  if (s.transforms.size() > 4) names += ", ...";
  return names + " (" + std::to_string(s.transforms.size()) + " transforms; import-mha FILE lists them)";
}

void runImport(const ImportOptions& o) {
  if (!o.transform.empty() && o.out.empty()) throw std::invalid_argument("--out CSV is needed with --transform");
  const PlusSequence sequence = readPlusSequence(o.input);
  if (o.transform.empty()) {  // what the file holds
    std::cout << nlohmann::json{{"frames", sequence.timestamps_s.size()}, {"transforms", transformsFound(sequence)}}.dump(2) << "\n";
    return;
  }
  const std::string name = plusTransformName(o.transform);  // the field name may be given whole
  if (!sequence.transforms.count(name)) throw std::invalid_argument(o.input + ": no " + name + "Transform; it has " + namesOf(sequence));
  const PlusTrackPoses track = plusTrackPoses(sequence, name);
  if (track.poses.empty()) throw std::invalid_argument(o.input + ": " + name + "Transform is OK in no frame");
  AtomicFile file(o.out);
  file.stream() << poseTrackCsv(track.poses);
  file.commit();
  const size_t left_out = track.frames_left_out;
  std::cout << "wrote " << o.out << " (" << track.poses.size() << " poses"
            << (left_out ? "; " + std::to_string(left_out) + " frames left out, their status not OK" : std::string()) << ")\n";
}

}  // namespace

void addImportMhaCommand(CLI::App& app) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App* c = app.add_subcommand(
      "import-mha", "Read a PLUS sequence file (.seq.mha / .igs.mha of tracker data, as PlusServer and 3D\n"
      "Slicer write): without --transform, list its transforms and how many frames each is OK in (JSON);\n"
      "with --transform NAME (e.g. BaseToTracker), write that tool's track as the pose CSV\n"
      "t,x,y,z,qw,qx,qy,qz (s, mm) that shape --base and render --base read, frames not OK left out");
  c->add_option("FILE", o->input, "PLUS sequence file")->required()->check(CLI::ExistingFile);
  c->add_option("--transform", o->transform, "the transform to import, e.g. BaseToTracker");
  c->add_option("--out", o->out, "pose CSV to write");
  c->callback([o] { runImport(*o); });
}

}  // namespace flexnav
