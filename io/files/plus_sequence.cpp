#include "io/files/plus_sequence.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/common/pose_check.h"
#include "io/files/input_paths.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

constexpr size_t kMaxFrames = 10'000'000;
constexpr std::string_view kFramePrefix = "Seq_Frame";

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<double> numbers(std::string_view text) {
  std::vector<double> values;
  for (text = trimmed(text); !text.empty(); text = trimmed(text)) {
    double v = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || (end != text.data() + text.size() && *end != ' ' && *end != '\t'))
      throw std::invalid_argument("'" + quotable(text.substr(0, text.find_first_of(" \t")), 20) + "' is not a number");
    values.push_back(v);
    text.remove_prefix(static_cast<size_t>(end - text.data()));
  }
  return values;
}

Eigen::Matrix4d transformOf(std::string_view text) {
  const std::vector<double> v = numbers(text);
  if (v.size() != 16) throw std::invalid_argument("a transform needs 16 numbers, not " + std::to_string(v.size()));
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = v[static_cast<size_t>(k)];
  // Its rigidity is judged where it is used, in the frames whose status is OK (import-mha).
  const PoseFault fault = transformFault(m);
  if (fault == PoseFault::kNotFinite || fault == PoseFault::kTooFar)
    throw std::invalid_argument(std::string("a transform: ") + poseFaultText(fault));
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) throw std::invalid_argument("a transform's last row is not 0 0 0 1");
  return m;
}

// "Seq_Frame0012_BaseToTrackerTransform" -> frame 12, field "BaseToTrackerTransform".
bool frameField(std::string_view key, size_t& frame, std::string_view& field) {
  if (key.substr(0, kFramePrefix.size()) != kFramePrefix) return false;
  key.remove_prefix(kFramePrefix.size());
  const auto [end, error] = std::from_chars(key.data(), key.data() + key.size(), frame);
  if (error != std::errc() || end == key.data() || end == key.data() + key.size() || *end != '_') return false;
  field = key.substr(static_cast<size_t>(end - key.data()) + 1);
  return !field.empty();
}

struct SampleFields {
  std::optional<double> timestamp;
  std::map<std::string, Eigen::Matrix4d> matrices;
  std::map<std::string, std::string> statuses;
};

void takeSampleField(SampleFields& f, std::string_view field, std::string_view value) {
  const auto endsIn = [&](std::string_view suffix) {
    return field.size() > suffix.size() && field.substr(field.size() - suffix.size()) == suffix;
  };
  if (field == "Timestamp") {
    const std::vector<double> v = numbers(value);
    if (v.size() != 1 || !std::isfinite(v[0])) throw std::invalid_argument("a timestamp must be one finite number");
    f.timestamp = v[0];
  } else if (endsIn("TransformStatus")) {
    f.statuses[std::string(field.substr(0, field.size() - 15))] = std::string(value);
  } else if (endsIn("Transform")) {
    f.matrices[std::string(field.substr(0, field.size() - 9))] = transformOf(value);
  }  // FrameNumber, ImageStatus and other fields: not FlexNav's
}

PlusSequence assemble(std::map<size_t, SampleFields>& frames, const std::string& source) {
  PlusSequence s;
  std::map<std::string, bool> names;
  for (const auto& [n, f] : frames)
    for (const auto& [name, m] : f.matrices) names[name] = true;
  for (const auto& [name, unused] : names) s.transforms[name];
  size_t expected = 0;
  for (auto& [n, f] : frames) {
    if (n != expected++) throw std::invalid_argument(source + ": frame " + std::to_string(expected - 1) + " is missing");
    if (!f.timestamp) throw std::invalid_argument(source + ": frame " + std::to_string(n) + " has no Timestamp");
    if (!s.timestamps_s.empty() && !(*f.timestamp > s.timestamps_s.back()))
      throw std::invalid_argument(source + ": frame " + std::to_string(n) + "'s timestamp does not increase");
    s.timestamps_s.push_back(*f.timestamp);
    for (auto& [name, track] : s.transforms) {
      const auto m = f.matrices.find(name);
      const auto status = f.statuses.find(name);
      const bool ok = m != f.matrices.end() && (status == f.statuses.end() || status->second == "OK");
      track.push_back(ok ? std::optional<Eigen::Matrix4d>(m->second) : std::nullopt);
    }
  }
  return s;
}

const char* statusOf(const PlusSequence& s, const std::string& name, size_t frame) {
  if (!s.transforms.at(name).at(frame)) return "MISSING";
  const auto invalid = s.invalid.find(name);
  return invalid != s.invalid.end() && frame < invalid->second.size() && invalid->second[frame] ? "INVALID" : "OK";
}

}  // namespace

std::string plusSequenceText(const PlusSequence& s) {
  std::ostringstream out;
  out.precision(10);
  out << "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\n"
      << "BinaryDataByteOrderMSB = False\nCenterOfRotation = 0 0 0\nCompressedData = False\n"
      << "DimSize = 0 0 " << s.timestamps_s.size() << "\nElementNumberOfChannels = 1\nElementSpacing = 1 1 1\n"
      << "ElementType = MET_UCHAR\nKinds = domain domain list\nOffset = 0 0 0\n"
      << "TransformMatrix = 1 0 0 0 1 0 0 0 1\nUltrasoundImageOrientation = MF\nUltrasoundImageType = BRIGHTNESS\n";
  for (size_t n = 0; n < s.timestamps_s.size(); ++n) {
    const std::string frame = formatted("Seq_Frame%04zu_", n);
    out << frame << "FrameNumber = " << n << "\n";
    for (const auto& [name, track] : s.transforms) {
      const Eigen::Matrix4d m = track.at(n).value_or(Eigen::Matrix4d::Identity());
      out << frame << name << "Transform =";
      for (int k = 0; k < 16; ++k) out << " " << m(k / 4, k % 4);
      out << "\n" << frame << name << "TransformStatus = " << statusOf(s, name, n) << "\n";
    }
    out << frame << "Timestamp = " << formatted("%.6f", s.timestamps_s[n]) << "\n";
  }
  out << "ElementDataFile = LOCAL\n";
  return out.str();
}

PlusSequence parsePlusSequence(std::string_view text, const std::string& source) {
  std::map<size_t, SampleFields> frames;
  std::optional<size_t> dim_frames;
  bool image = false, data_file = false;
  size_t line_number = 0;
  for (size_t start = 0; start < text.size() && !data_file; ++line_number) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = trimmed(text.substr(start, end - start));
    start = end + 1;
    if (line.empty()) continue;
    const size_t equals = line.find('=');
    const std::string at = source + ": line " + std::to_string(line_number + 1) + ": ";
    if (equals == std::string_view::npos) throw std::invalid_argument(at + "not a 'Name = value' line");
    const std::string_view key = trimmed(line.substr(0, equals)), value = trimmed(line.substr(equals + 1));
    try {
      size_t frame = 0;
      std::string_view field;
      if (key == "ObjectType") {
        image = value == "Image";
      } else if (key == "DimSize") {
        const std::vector<double> d = numbers(value);
        if (d.size() != 3 || d[0] != 0 || d[1] != 0 || !(d[2] >= 0 && d[2] <= kMaxFrames) || d[2] != std::floor(d[2]))
          throw std::invalid_argument("DimSize must be 0 0 N (tracker data, no image)");
        dim_frames = static_cast<size_t>(d[2]);
      } else if (key == "ElementDataFile") {
        data_file = true;
      } else if (frameField(key, frame, field)) {
        if (frame >= kMaxFrames) throw std::invalid_argument("frame number beyond 10,000,000");
        takeSampleField(frames[frame], field, value);
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + e.what());
    }
    if (line_number == 0 && !image) throw std::invalid_argument(source + ": not a MetaImage (.mha) file: it must start with ObjectType = Image");
  }
  if (!image) throw std::invalid_argument(source + ": not a MetaImage (.mha) file: it must start with ObjectType = Image");
  if (!dim_frames) throw std::invalid_argument(source + ": no DimSize line");
  if (!data_file) throw std::invalid_argument(source + ": no ElementDataFile line (cut short?)");
  if (frames.size() != *dim_frames)
    throw std::invalid_argument(source + ": DimSize says " + std::to_string(*dim_frames) + " frames, the file has " +
                                std::to_string(frames.size()));
  return assemble(frames, source);
}

PlusSequence readPlusSequence(const std::string& path) {
  return parsePlusSequence(fileText(path, "sequence file"), path);
}

}  // namespace flexnav
