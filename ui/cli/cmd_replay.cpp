// flexnav replay: a recording back out as the IMU chain CSV the rest of the pipeline reads, or
// its shapes as a PLUS sequence file of every sensor's pose (3D Slicer, PLUS).
#include <iostream>
#include <memory>
#include <stdexcept>

#include "core/common/units.h"
#include "core/shape/shape_trust_report.h"
#include "io/files/atomic_file.h"
#include "io/files/plus_sequence.h"
#include "io/files/shape_plus_sequence.h"
#include "io/offline/recording_imu_csv.h"
#include "io/offline/recording_shapes.h"
#include "io/recording/recording.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

struct ReplayOptions {
  std::string rec, csv, mha;
  bool accept_damage = false;
  double every_ms = 100.0, cradle_s = 3.0;
};

// Read once before anything is written, so that a damaged recording is refused (or its damage
// said in the CSV's first lines) without a half-written output.
RecordingDamage refuseDamage(const ReplayOptions& o) {
  const RecordingDamage damage = scanRecordingDamage(o.rec);
  if (damage.spans && !o.accept_damage)
    throw std::runtime_error(o.rec + ": " + damageSummary(damage) + "; --accept-damage exports the sound records");
  return damage;
}

// The shapes as the live stream makes them (as `render` and the ParaView reader do), as poses.
std::size_t exportMha(const ReplayOptions& o) {
  refuseDamage(o);
  RecordingShapeOptions options;
  options.settings.every_s = secondsOfMs(o.every_ms);
  options.settings.cradle_s = o.cradle_s;
  options.settings.cradle_if_rested = true;
  const RecordingShapes recorded = shapesOfRecording(o.rec, options);
  if (recorded.shapes.empty()) throw std::runtime_error(o.rec + ": no shape could be made (it ends in the cradle time)");
  AtomicFile file(o.mha);
  file.stream() << plusSequenceText(plusSequenceOfShapes(recorded.shapes, recorded.sensor_arcs_mm));
  file.commit();
  std::cerr << untrustedShapesWarning(recorded.shapes);  // their sensors' poses are written INVALID
  return recorded.shapes.size();
}

std::uint64_t exportCsv(const ReplayOptions& o) { return exportImuChainCsv(o.rec, o.csv, refuseDamage(o)); }

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* c = app.add_subcommand(
      "replay", "Replay a recording. --export-csv writes the IMU chain CSV t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz:\n"
      "t in s from the first frame (device clock; after a reconnect the host clock places the new\n"
      "segment), sensor = index in the frame (the instrument's order),\n"
      "one row per sensor per frame. With an instrument in the recording: m/s^2, rad/s, uT from its\n"
      "raw_scale (or the ICM-20948 LSBs); without one: raw int16 counts, said in a # comment line.\n"
      "--export-mha writes the shapes (as the live view makes them, every --every-ms) as a PLUS\n"
      "sequence file (.seq.mha, 3D Slicer's Sequences module opens it): per shape BaseToTracker and\n"
      "SensorNNToTracker, 4x4 in mm. Outputs are written atomically; a cut recording replays up to\n"
      "its last whole record. A damaged record (a failed CRC) is an error unless --accept-damage:\n"
      "then the sound records around it are exported (the CSV says so in a # comment line).");
  c->add_option("REC", o->rec, "recording from flexnav record")->required();
  auto* csv = c->add_option("--export-csv", o->csv, "IMU chain CSV to write");
  auto* mha = c->add_option("--export-mha", o->mha, "PLUS sequence file (.seq.mha) of the poses to write");
  csv->excludes(mha);
  c->add_option("--every-ms", o->every_ms, "--export-mha: one shape every this many ms")
      ->check(CLI::Range(1.0, 60000.0))->capture_default_str();
  c->add_option("--cradle-s", o->cradle_s, "--export-mha: cradle time at the start (a recording that moves at once goes without)")
      ->check(CLI::Range(0.0, 600.0))->capture_default_str();
  c->add_flag("--accept-damage", o->accept_damage, "export a damaged recording's sound records");
  c->callback([o] {
    if (o->csv.empty() && o->mha.empty()) throw std::invalid_argument("give --export-csv FILE or --export-mha FILE");
    if (!o->mha.empty()) {
      const std::size_t frames = exportMha(*o);
      std::cout << "wrote " << o->mha << " (" << frames << " frames)\n";
      return;
    }
    const std::uint64_t rows = exportCsv(*o);
    std::cout << "wrote " << o->csv << " (" << rows << " rows)\n";
  });
}

}  // namespace flexnav
