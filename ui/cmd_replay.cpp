// flexnav replay: a recording back out as the IMU chain CSV the rest of the pipeline reads.
#include <iostream>
#include <memory>

#include "core/raw_counts.h"
#include "io/atomic_file.h"
#include "io/raw_scale_json.h"
#include "io/recording.h"
#include "io/stream_clock.h"
#include "io/text_format.h"
#include "ui/commands.h"

namespace flexnav {

namespace {

void writeUnitsComment(std::ostream& out, const std::string& rec, const RecordingHeader& header, const InstrumentRawScale* raw) {
  out << "# flexnav replay of " << rec << " (device " << header.device << ", started " << header.started_utc << ")\n";
  if (!raw) {
    out << "# raw int16 counts, not physical units: the recording has no instrument config (record --instrument)\n";
    return;
  }
  out << formatted("# physical units (m/s^2, rad/s, uT) = counts x %.9g, %.9g, %.9g per count (%s)\n",
                   raw->scale.accel_mps2_per_count, raw->scale.gyro_radps_per_count, raw->scale.mag_uT_per_count,
                   raw->from_config ? "the instrument's raw_scale" : "ICM-20948 LSBs: the instrument config has no raw_scale");
}

std::uint64_t exportCsv(const std::string& rec, const std::string& csv_path) {
  RecordingReader reader(rec);
  const RecordingHeader& header = reader.header();
  std::unique_ptr<InstrumentRawScale> raw;
  if (!header.instrument_json.empty())
    raw = std::make_unique<InstrumentRawScale>(rawScaleOfInstrument(header.instrument_json, rec));
  AtomicFile file(csv_path);
  std::ostream& out = file.stream();
  writeUnitsComment(out, rec, header, raw.get());
  out << "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n";
  DecodedFrame frame;
  std::uint64_t rows = 0, received_us = 0;
  StreamClock clock;
  int segment = 0;
  while (reader.nextFrame(frame, &received_us)) {
    const double t_s = clock.seconds(frame, received_us, reader.segment() != segment);
    segment = reader.segment();
    for (std::size_t i = 0; i < frame.sensors.size(); ++i, ++rows) {
      const RawCounts& c = frame.sensors[i];
      if (!raw) {
        out << formatted("%.6f,%zu,%d,%d,%d,%d,%d,%d,%d,%d,%d\n", t_s, i, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]);
        continue;
      }
      const ImuSample s = physicalSample(c, raw->scale, t_s, static_cast<int>(i));
      out << formatted("%.6f,%zu,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n", t_s, i, s.accel_mps2.x(), s.accel_mps2.y(),
                       s.accel_mps2.z(), s.gyro_radps.x(), s.gyro_radps.y(), s.gyro_radps.z(), s.mag_uT.x(), s.mag_uT.y(), s.mag_uT.z());
    }
  }
  file.commit();
  return rows;
}

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto rec = std::make_shared<std::string>();
  auto csv = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "replay", "Replay a recording. --export-csv writes the IMU chain CSV t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz:\n"
      "t in s from the first frame (device clock; after a reconnect the host clock places the new\n"
      "segment), sensor = index in the frame (the instrument's order),\n"
      "one row per sensor per frame. With an instrument in the recording: m/s^2, rad/s, uT from its\n"
      "raw_scale (or the ICM-20948 LSBs); without one: raw int16 counts, said in a # comment line.\n"
      "The CSV is written atomically; a cut recording replays up to its last whole record.");
  c->add_option("REC", *rec, "recording from flexnav record")->required();
  c->add_option("--export-csv", *csv, "CSV to write")->required();
  c->callback([rec, csv] {
    const std::uint64_t rows = exportCsv(*rec, *csv);
    std::cout << "wrote " << *csv << " (" << rows << " rows)\n";
  });
}

}  // namespace flexnav
