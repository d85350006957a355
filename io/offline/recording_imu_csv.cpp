#include "io/offline/recording_imu_csv.h"

#include <memory>

#include "core/common/raw_counts.h"
#include "io/files/atomic_file.h"
#include "io/files/csv_rows.h"
#include "io/files/raw_scale_json.h"
#include "io/files/text_format.h"
#include "io/process/stop_request.h"
#include "io/recording/timed_frames.h"

namespace flexnav {

namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

std::string unitsComment(const std::string& rec, const RecordingHeader& header, const InstrumentRawScale* raw) {
  const std::string about = "# flexnav replay of " + rec + " (device " + header.device + ", started " + header.started_utc + ")\n";
  if (!raw) return about + "# raw int16 counts, not physical units: the recording has no instrument config (record --instrument)\n";
  return about + formatted("# physical units (m/s^2, rad/s, uT) = counts x %.9g, %.9g, %.9g per count (%s)\n",
                   raw->scale.accel_mps2_per_count, raw->scale.gyro_radps_per_count, raw->scale.mag_uT_per_count,
                   raw->from_config ? "the instrument's raw_scale" : "ICM-20948 LSBs: the instrument config has no raw_scale");
}

std::string damageComment(const RecordingDamage& damage) {
  return damage.spans ? "# damaged recording: " + damageSummary(damage) + "; the frames there are lost\n" : "";
}

// One row per sensor of `frame`: its counts, or its physical sample when the scale is known.
void addRows(CsvRows& out, const DecodedFrame& frame, double t_s, const InstrumentRawScale* raw) {
  for (std::size_t i = 0; i < frame.sensors.size(); ++i) {
    const RawCounts& c = frame.sensors[i];
    out.fixed(t_s, 6).integer(static_cast<long long>(i));
    if (!raw) {
      for (const std::int16_t count : c) out.integer(count);
    } else {
      const ImuSample s = physicalSample(c, raw->scale, t_s, static_cast<int>(i));
      for (const Eigen::Vector3d* v : {&s.accel_mps2, &s.gyro_radps, &s.mag_uT})
        out.general(v->x(), 7).general(v->y(), 7).general(v->z(), 7);
    }
    out.endRow();
  }
}

}  // namespace

std::uint64_t exportImuChainCsv(const std::string& rec, const std::string& csv_path, const RecordingDamage& damage) {
  RecordingReader reader(rec);
  const RecordingHeader& header = reader.header();
  std::unique_ptr<InstrumentRawScale> raw;
  if (!header.instrument_json.empty())
    raw = std::make_unique<InstrumentRawScale>(rawScaleOfInstrument(header.instrument_json, rec));
  AtomicFile file(csv_path);
  CsvRows out(unitsComment(rec, header, raw.get()) + damageComment(damage) + "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz");
  DecodedFrame frame;
  std::uint64_t rows = 0;
  double t_s = 0.0;
  TimedFrames frames(reader);  // late frames passed over: the CSV's times increase
  while (frames.next(frame, t_s)) {
    addRows(out, frame, t_s, raw.get());
    rows += frame.sensors.size();
    if (out.str().size() > kFlushBytes) {
      out.moveTo(file.stream());
      throwIfStopRequested();
    }
  }
  out.moveTo(file.stream());
  file.commit();
  return rows;
}

}  // namespace flexnav
