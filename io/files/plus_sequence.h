#pragma once
// PLUS toolkit sequence files of tracker data (.seq.mha / .igs.mha, as PlusServer records and 3D
// Slicer's Sequences module opens): a MetaImage header with no image (DimSize = 0 0 N) whose
// per-frame fields hold each tool's 4x4 transform (16 numbers, row-major, mm), its status and the
// frame's timestamp. FlexNav writes every sensor's pose and the base per frame; it reads a PLUS
// recording's tool track (a tracked base, say) into its own pose CSV.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct PlusSequence {
  std::vector<double> timestamps_s;  // one per frame
  /// Per transform name ("BaseToTracker", "Sensor07ToTracker"), one entry per frame: the matrix,
  /// or nothing where its status is not OK (MISSING, INVALID, ...) or it is absent.
  std::map<std::string, std::vector<std::optional<Eigen::Matrix4d>>> transforms;
  /// Writing only: per transform name, the frames (true) whose matrix is written with status
  /// INVALID, known but not to be used (a shape not to be trusted); absent names or frames: OK.
  std::map<std::string, std::vector<bool>> invalid;
};

/// The file's text; every transform must have one entry per timestamp.
std::string plusSequenceText(const PlusSequence& sequence);

/// Throws std::invalid_argument "SOURCE: reason" (a line number where one is at fault): not a
/// MetaImage, DimSize that is not 0 0 N or disagrees with the frames, a frame without a
/// timestamp, a transform without 16 finite numbers or beyond 1 km, a bottom row that is not
/// 0 0 0 1, timestamps that do not increase.
PlusSequence parsePlusSequence(std::string_view text, const std::string& source);
PlusSequence readPlusSequence(const std::string& path);

}  // namespace flexnav
