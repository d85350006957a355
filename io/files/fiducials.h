#pragma once
// Fiducial point files, read and written: CSV `label,x,y,z` (mm), 3D Slicer markups `.fcsv`
// and `.mrk.json`. Slicer's files may be LPS or RAS; FlexNav keeps what the file says and
// converts on request, so two files in different conventions still register correctly.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexnav {

enum class AnatomicalConvention { kNone, kRas, kLps };  // kNone: plain CSV, no convention

struct FiducialSet {
  std::vector<std::string> labels;
  std::vector<Eigen::Vector3d> points_mm;
  AnatomicalConvention convention = AnatomicalConvention::kNone;
};

/// By extension: .csv, .fcsv, .mrk.json. Throws std::runtime_error "FILE: reason" (unknown
/// format, missing columns, non-numbers, no points, duplicate labels).
FiducialSet readFiducials(const std::string& path);
/// By extension, atomically.
void writeFiducials(const std::string& path, const FiducialSet& set);

/// The same points in `convention` (RAS <-> LPS flips x and y); kNone passes through.
FiducialSet inConvention(const FiducialSet& set, AnatomicalConvention convention);

struct MatchedFiducials {
  std::vector<std::string> labels;
  std::vector<Eigen::Vector3d> moving, fixed;
};

/// Pairs points by label. Throws std::invalid_argument listing labels found in one set only.
MatchedFiducials matchByLabel(const FiducialSet& moving, const FiducialSet& fixed);

/// The fiducials of `all` whose labels `seen` has too, in `all`'s order (those a camera found).
FiducialSet withLabelsOf(const FiducialSet& all, const FiducialSet& seen);

/// The same fiducials in another frame: `a_to_b` takes their points from A into B.
FiducialSet transformedFiducials(const FiducialSet& set, const Eigen::Isometry3d& a_to_b);

}  // namespace flexnav
