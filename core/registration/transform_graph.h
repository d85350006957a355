#pragma once
// Named transforms composed along a graph: each is named FromToTo ("InstrumentToTracker"),
// stored once, and any other is composed along the graph (inverses included), e.g.
// InstrumentToModel from InstrumentToTracker and ModelToTracker. `flexnav frames` composes the
// transform files that `register` writes with it. A transform travels as a NamedTransform (into
// a recording's header, the scene, the ParaView filters), so that the code says which frame goes to which.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexnav {

/// One transform and its FromToTo name: {"InstrumentToModel", M} takes instrument coordinates
/// (mm) into model coordinates (mm).
struct NamedTransform {
  std::string name;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();

  /// "ModelToInstrument" with the inverse matrix; throws std::invalid_argument if the name is not FromToTo.
  NamedTransform inverse() const;
};

class TransformGraph {
 public:
  /// `transform.name` is "AToB". Replaces an earlier A-B edge. Throws std::invalid_argument for
  /// a name that is not FromToTo or a matrix that is not invertible.
  void set(const NamedTransform& transform);
  /// Composes "AToB" along the graph; throws std::invalid_argument if the frames are unknown
  /// or not connected.
  NamedTransform get(const std::string& name) const;
  /// get() as a rigid transform, for a graph of rigid registrations (the caller's to know).
  Eigen::Isometry3d getIsometry(const std::string& name) const { return Eigen::Isometry3d(get(name).matrix); }
  bool has(const std::string& name) const;
  std::vector<std::string> frames() const;

  /// Splits "InstrumentToTracker" into {"Instrument", "Tracker"}; throws if there is no "To"
  /// between two capitalised names.
  static std::pair<std::string, std::string> split(const std::string& name);
  static bool isTransformName(const std::string& name);

 private:
  std::map<std::pair<std::string, std::string>, Eigen::Matrix4d> edges_;  // both directions
};

}  // namespace flexnav
