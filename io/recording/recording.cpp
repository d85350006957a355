#include "io/recording/recording.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include "core/common/pose_check.h"
#include "flexnav_frame.h"
#include "io/files/bounded_json.h"
#include "io/files/input_paths.h"
#include "io/files/transform_json.h"
#include "io/process/stop_request.h"

namespace flexnav {

namespace {

using nlohmann::json;

constexpr std::array<char, 8> kMagic = {'F', 'L', 'E', 'X', 'N', 'R', 'E', 'C'};
constexpr std::size_t kHeaderFixedBytes = 16;     // magic, version u16, reserved u16, JSON length u32
constexpr std::size_t kRecordHeadBytes = 8;       // type u8, reserved 3, payload length u32
constexpr std::size_t kCrcBytes = 4;
constexpr std::uint32_t kMaxHeaderJson = 16u << 20;  // instrument and calibration fit many times over
constexpr std::uint32_t kMaxPayload = 1u << 20;      // a frame is 1174 bytes at most

void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put16(out, static_cast<std::uint16_t>(v));
  put16(out, static_cast<std::uint16_t>(v >> 16));
}
void put64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  put32(out, static_cast<std::uint32_t>(v));
  put32(out, static_cast<std::uint32_t>(v >> 32));
}
std::uint32_t get32(const std::uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint64_t get64(const std::uint8_t* p) { return get32(p) | (static_cast<std::uint64_t>(get32(p + 4)) << 32); }
void putDouble(std::vector<std::uint8_t>& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  put64(out, bits);
}
double getDouble(const std::uint8_t* p) {
  const std::uint64_t bits = get64(p);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

constexpr std::size_t kBasePoseBytes = 16 + 7 * 8;
constexpr std::uint8_t kLastRecordType = 4;

// A base record's pose; nullopt when its numbers make no pose (a sound CRC over nonsense).
std::optional<TrackedPose> basePoseOf(const std::vector<std::uint8_t>& payload) {
  if (payload.size() != kBasePoseBytes) return std::nullopt;
  TrackedPose pose;
  pose.unix_us = get64(payload.data());
  pose.received_unix_us = get64(payload.data() + 8);
  double v[7];
  for (int i = 0; i < 7; ++i) v[i] = getDouble(payload.data() + 16 + 8 * i);
  pose.pose.position_mm = {v[0], v[1], v[2]};
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (poseFault(pose.pose.position_mm, q) != PoseFault::kNone) return std::nullopt;
  pose.pose.orientation = q.normalized();
  return pose;
}

json optionalJson(const std::string& text) { return text.empty() ? json(nullptr) : parseJson(text); }

std::vector<std::uint8_t> headerBytes(const RecordingHeader& h) {
  const json j = {{"sensors", h.sensors}, {"device", h.device}, {"started_utc", h.started_utc},
                  {"wire_format", h.wire_format}, {"instrument", optionalJson(h.instrument_json)},
                  {"calibration", optionalJson(h.calibration_json)},
                  {"instrument_to_model", h.shapes_to_model ? parseJson(transformJsonText(*h.shapes_to_model)) : json(nullptr)},
                  {"base", h.base_source}};
  const std::string text = j.dump();
  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  put16(out, h.base_source.empty() ? 1 : kRecordingFormatVersion);
  put16(out, 0);
  put32(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
  put32(out, crc32(out.data(), out.size()));
  return out;
}

void appendRecord(std::vector<std::uint8_t>& out, RecordType type, const std::vector<std::uint8_t>& payload) {
  const std::size_t start = out.size();
  out.push_back(static_cast<std::uint8_t>(type));
  out.insert(out.end(), 3, 0);
  put32(out, static_cast<std::uint32_t>(payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  put32(out, crc32(out.data() + start, out.size() - start));
}

std::vector<std::uint8_t> wireFrame(const DecodedFrame& frame) {
  std::vector<std::int16_t> samples;
  samples.reserve(frame.sensors.size() * FLEXNAV_AXES);
  for (const auto& sensor : frame.sensors) samples.insert(samples.end(), sensor.begin(), sensor.end());
  std::vector<std::uint8_t> bytes(FLEXNAV_FRAME_BYTES(frame.sensors.size()));
  // The same bytes the device sent: the encoding is deterministic and the reserved byte 0.
  const std::size_t length = flexnav_encode_frame(bytes.data(), bytes.size(), frame.sequence,
                                                  static_cast<std::uint32_t>(frame.timestamp_us),
                                                  static_cast<std::uint8_t>(frame.sensors.size()), samples.data());
  if (length == 0) throw std::invalid_argument("frame with " + std::to_string(frame.sensors.size()) + " sensors cannot be encoded");
  return bytes;
}

json statsJson(const DecoderStats& s) {
  return {{"frames", s.frames}, {"crc_errors", s.crc_errors}, {"dropped_frames", s.dropped_frames},
          {"out_of_order", s.out_of_order}, {"resyncs", s.resyncs}, {"bytes_skipped", s.bytes_skipped},
          {"unsupported", s.unsupported}, {"long_lines", s.long_lines}, {"malformed_lines", s.malformed_lines},
          {"wrong_sensors", s.wrong_sensors}, {"time_backwards", s.time_backwards}, {"time_leaps", s.time_leaps},
          {"sequence_jumps", s.sequence_jumps}, {"clock_restarts", s.clock_restarts}};
}

DecoderStats statsFrom(const json& j) {
  DecoderStats s;
  s.frames = j.value("frames", 0ull);
  s.crc_errors = j.value("crc_errors", 0ull);
  s.dropped_frames = j.value("dropped_frames", 0ull);
  s.out_of_order = j.value("out_of_order", 0ull);
  s.resyncs = j.value("resyncs", 0ull);
  s.bytes_skipped = j.value("bytes_skipped", 0ull);
  s.unsupported = j.value("unsupported", 0ull);
  s.long_lines = j.value("long_lines", 0ull);
  s.malformed_lines = j.value("malformed_lines", 0ull);
  s.wrong_sensors = j.value("wrong_sensors", 0ull);
  s.time_backwards = j.value("time_backwards", 0ull);
  s.time_leaps = j.value("time_leaps", 0ull);
  s.sequence_jumps = j.value("sequence_jumps", 0ull);
  s.clock_restarts = j.value("clock_restarts", 0ull);
  return s;
}

std::string jsonText(const json& j) { return j.is_null() ? std::string() : j.dump(); }

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t length, std::uint32_t crc) {
  // zlib's takes a 32-bit length: fed in pieces so that any length is whole.
  constexpr std::size_t kPiece = 1u << 30;
  uLong value = crc;
  for (std::size_t done = 0; done < length; done += kPiece)
    value = ::crc32(value, data + done, static_cast<uInt>(std::min(kPiece, length - done)));
  return static_cast<std::uint32_t>(value);
}

std::string shapesToModelName(const RecordedSession& session) {
  return session.base_source.empty() ? "InstrumentToModel" : "TrackerToModel";
}

const char* tailName(RecordingTail tail) {
  switch (tail) {
    case RecordingTail::kComplete: return "complete";
    case RecordingTail::kTruncated: return "truncated";
    case RecordingTail::kDamaged: return "damaged";
  }
  return "?";
}

std::string damageSummary(const RecordingDamage& damage) {
  if (damage.spans == 0) return "";
  return std::to_string(damage.spans) + (damage.spans == 1 ? " damaged span (" : " damaged spans (") +
         std::to_string(damage.bytes) + " bytes from byte " + std::to_string(damage.first_offset) + ") skipped";
}

RecordingDamage scanRecordingDamage(const std::string& path) {
  constexpr std::uint64_t kFramesBetweenStopChecks = 4096;  // a few ms of reading
  RecordingReader reader(path);
  DecodedFrame frame;
  for (std::uint64_t n = 0; reader.nextFrame(frame); ++n)
    if (n % kFramesBetweenStopChecks == 0) throwIfStopRequested();
  return reader.damage();
}

// ---- writer

RecordingWriter::RecordingWriter(const std::string& path, const RecordingHeader& header)
    : path_(path), temp_path_(path + ".tmp." + std::to_string(::getpid())), cleanup_(temp_path_) {
  const std::vector<std::uint8_t> head = headerBytes(header);  // bad JSON throws before the file exists
  refuseOutputOverInput(path);
  fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  try {
    writeAll(head);
  } catch (const std::exception&) {  // a full disk: no destructor runs, so no empty temporary is left here
    ::close(fd_);
    ::unlink(temp_path_.c_str());
    throw;
  }
}

RecordingWriter::~RecordingWriter() {
  try {
    flush();
    if (!failed_) placeFile();  // a recording without frames, closed without error
  } catch (const std::exception&) {
    // A destructor cannot report it; callers that care flush() first.
  }
  ::close(fd_);
  if (!placed_) ::unlink(temp_path_.c_str());  // an existing file of that name stays as it was
}

// The recording takes the place of `path` only once it holds its first frame on disk, so a start
// that fails (a full disk, a device that sends nothing usable) leaves an existing file whole.
void RecordingWriter::placeFile() {
  if (placed_) return;
  ::fdatasync(fd_);
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  placed_ = true;
  cleanup_.release();
}

void RecordingWriter::addFrame(const DecodedFrame& frame, std::uint64_t received_unix_us) {
  std::vector<std::uint8_t> payload;
  put64(payload, received_unix_us);
  const std::vector<std::uint8_t> wire = wireFrame(frame);
  payload.insert(payload.end(), wire.begin(), wire.end());
  appendRecord(pending_, RecordType::kFrame, payload);
  has_frame_ = true;
}

void RecordingWriter::addStats(const DecoderStats& stats) {
  const std::string text = statsJson(stats).dump();
  appendRecord(pending_, RecordType::kStats, std::vector<std::uint8_t>(text.begin(), text.end()));
}

void RecordingWriter::addRestart() { appendRecord(pending_, RecordType::kRestart, {}); }

void RecordingWriter::addBasePose(const TrackedPose& pose) {
  std::vector<std::uint8_t> payload;
  put64(payload, pose.unix_us);
  put64(payload, pose.received_unix_us);
  const Eigen::Vector3d& p = pose.pose.position_mm;
  const Eigen::Quaterniond& q = pose.pose.orientation;
  for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) putDouble(payload, v);
  appendRecord(pending_, RecordType::kBasePose, payload);
}

void RecordingWriter::flush() {
  if (pending_.empty()) return;
  std::vector<std::uint8_t> bytes;
  bytes.swap(pending_);
  writeAll(bytes);
  if (has_frame_) placeFile();
}

void RecordingWriter::sync() { ::fdatasync(fd_); }

void RecordingWriter::writeAll(const std::vector<std::uint8_t>& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed_ = true;
      throw std::runtime_error("writing " + path_ + " failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

// ---- reader

RecordingReader::RecordingReader(const std::string& path)
    : path_(path), in_(openInput(path, "recording", std::ios::binary)) {
  in_.seekg(0, std::ios::end);
  file_bytes_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  std::vector<std::uint8_t> head(kHeaderFixedBytes);
  in_.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const std::size_t got = static_cast<std::size_t>(in_.gcount());
  if (got < kMagic.size() || std::memcmp(head.data(), kMagic.data(), kMagic.size()) != 0)
    throw std::runtime_error(path + ": not a FlexNav recording (bad magic)");
  if (got < kHeaderFixedBytes) throw std::runtime_error(path + ": truncated recording header");
  const unsigned version = head[8] | (head[9] << 8);
  if (version < 1 || version > kRecordingFormatVersion)
    throw std::runtime_error(path + ": recording format version " + std::to_string(version) +
                             " is not supported (this build reads versions 1 to " + std::to_string(kRecordingFormatVersion) + ")");
  format_version_ = static_cast<int>(version);
  const std::uint32_t json_length = get32(head.data() + 12);
  if (json_length > kMaxHeaderJson) throw std::runtime_error(path + ": damaged recording header (length)");
  if (file_bytes_ < kHeaderFixedBytes + json_length + kCrcBytes) throw std::runtime_error(path + ": truncated recording header");
  head.resize(kHeaderFixedBytes + json_length + kCrcBytes);
  in_.read(reinterpret_cast<char*>(head.data() + kHeaderFixedBytes), json_length + kCrcBytes);
  if (static_cast<std::size_t>(in_.gcount()) != json_length + kCrcBytes) throw std::runtime_error(path + ": truncated recording header");
  if (crc32(head.data(), kHeaderFixedBytes + json_length) != get32(head.data() + kHeaderFixedBytes + json_length))
    throw std::runtime_error(path + ": damaged recording header (CRC mismatch)");
  try {
    const json j = parseJson(std::string(head.begin() + kHeaderFixedBytes, head.begin() + kHeaderFixedBytes + json_length));
    header_.sensors = j.at("sensors").get<int>();
    header_.device = j.value("device", "");
    header_.started_utc = j.value("started_utc", "");
    header_.wire_format = j.value("wire_format", "binary");
    header_.instrument_json = jsonText(j.value("instrument", json(nullptr)));
    header_.calibration_json = jsonText(j.value("calibration", json(nullptr)));
    header_.base_source = j.value("base", "");
    const json to_model = j.value("instrument_to_model", json(nullptr));
    if (!to_model.is_null())
      header_.shapes_to_model = parseNamedTransform(to_model.dump(), "its instrument_to_model", shapesToModelName(header_));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": damaged recording header (" + jsonReason(e) + ")");
  }
  tail_offset_ = kHeaderFixedBytes + json_length + kCrcBytes;
  decoder_ = FrameDecoder(static_cast<std::size_t>(std::max(header_.sensors, 0)));
}

// One record at tail_offset_ (the stream is there). kCut: the file ends inside it; kBad: its head
// or CRC is wrong.
RecordingReader::ReadResult RecordingReader::readRecord(RecordType& type, std::vector<std::uint8_t>& payload) {
  std::uint8_t head[kRecordHeadBytes];
  in_.read(reinterpret_cast<char*>(head), sizeof head);
  const std::size_t got = static_cast<std::size_t>(in_.gcount());
  if (got == 0) return ReadResult::kEnd;
  if (got < sizeof head) return ReadResult::kCut;
  const std::uint32_t length = get32(head + 4);
  if (length > kMaxPayload || head[0] < 1 || head[0] > kLastRecordType) return ReadResult::kBad;
  payload.resize(length + kCrcBytes);
  in_.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  if (static_cast<std::size_t>(in_.gcount()) < payload.size()) return ReadResult::kCut;
  if (crc32(payload.data(), length, crc32(head, sizeof head)) != get32(payload.data() + length)) return ReadResult::kBad;
  payload.resize(length);
  type = static_cast<RecordType>(head[0]);
  record_bytes_ = sizeof head + length + kCrcBytes;
  return ReadResult::kRecord;
}

// Whether a whole record with a sound head and CRC starts at `offset`.
bool RecordingReader::soundRecordAt(std::uint64_t offset) {
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  RecordType type;
  std::vector<std::uint8_t> payload;
  return readRecord(type, payload) == ReadResult::kRecord;
}

// From the bad record at tail_offset_, the next offset where a sound record starts: the writer
// leaves the three reserved head bytes zero, so few offsets need their CRC checked. Counts the
// bytes passed over as damage; false (the stream at the end) when no sound record follows.
bool RecordingReader::skipToNextSoundRecord() {
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<std::uint8_t> chunk;
  for (std::uint64_t base = tail_offset_ + 1; base + kRecordHeadBytes + kCrcBytes <= file_bytes_; base += kChunk) {
    chunk.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kChunk + kRecordHeadBytes, file_bytes_ - base)));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(base));
    in_.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size()));
    for (std::size_t i = 0; i + kRecordHeadBytes <= chunk.size() && i < kChunk; ++i) {
      const std::uint8_t* h = chunk.data() + i;
      if (h[0] < 1 || h[0] > kLastRecordType || h[1] || h[2] || h[3] || get32(h + 4) > kMaxPayload) continue;
      if (!soundRecordAt(base + i)) continue;
      if (damage_.spans++ == 0) damage_.first_offset = tail_offset_;
      damage_.bytes += base + i - tail_offset_;
      tail_offset_ = base + i;
      in_.clear();
      in_.seekg(static_cast<std::streamoff>(tail_offset_));
      return true;
    }
  }
  return false;
}

// A sound record whose content makes no sense is damage of its own length.
void RecordingReader::skipRecord() {
  if (damage_.spans++ == 0) damage_.first_offset = tail_offset_;
  damage_.bytes += record_bytes_;
  tail_offset_ += record_bytes_;
}

bool RecordingReader::nextFrame(DecodedFrame& frame, std::uint64_t* received_unix_us,
                                std::vector<std::uint8_t>* wire_bytes) {
  RecordType type;
  std::vector<std::uint8_t> payload;
  while (!done_) {
    const ReadResult result = readRecord(type, payload);
    if (result == ReadResult::kEnd) {
      tail_ = RecordingTail::kComplete;
      done_ = true;
      break;
    }
    if (result != ReadResult::kRecord) {
      if (skipToNextSoundRecord()) continue;
      tail_ = result == ReadResult::kCut ? RecordingTail::kTruncated : RecordingTail::kDamaged;
      done_ = true;
      break;
    }
    if (type == RecordType::kStats) {
      try {
        live_stats_ = statsFrom(parseJson(std::string(payload.begin(), payload.end())));
        tail_offset_ += record_bytes_;
      } catch (const std::exception&) {
        skipRecord();  // passed its CRC yet is not a stats record
      }
      continue;
    }
    if (type == RecordType::kBasePose) {
      if (const auto pose = basePoseOf(payload)) {
        base_poses_.push_back(*pose);
        tail_offset_ += record_bytes_;
      } else {
        skipRecord();
      }
      continue;
    }
    if (type == RecordType::kRestart) {
      earlier_segments_ = storedStats();
      decoder_ = FrameDecoder(static_cast<std::size_t>(std::max(header_.sensors, 0)));
      ++segment_;
      tail_offset_ += record_bytes_;
      continue;
    }
    // A frame record holds exactly one wire frame, after the 8-byte receive time.
    std::vector<DecodedFrame> decoded;
    const std::uint64_t refused = decoder_.stats().refused();
    if (payload.size() > 8) decoded = decoder_.push(payload.data() + 8, payload.size() - 8);
    if (decoded.empty() && decoder_.stats().refused() == refused + 1) {  // sound, but it lies (an older recorder kept it)
      tail_offset_ += record_bytes_;
      continue;
    }
    if (decoded.size() != 1) {
      earlier_segments_ = storedStats();  // the decoder may hold a part of it: start it afresh
      decoder_ = FrameDecoder(static_cast<std::size_t>(std::max(header_.sensors, 0)));
      skipRecord();
      continue;
    }
    frame = std::move(decoded.front());
    if (received_unix_us) *received_unix_us = get64(payload.data());
    if (wire_bytes) wire_bytes->assign(payload.begin() + 8, payload.end());
    tail_offset_ += record_bytes_;
    return true;
  }
  return false;
}

}  // namespace flexnav
