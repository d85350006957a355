#pragma once
// Named transforms composed along a graph: each is named FromToTo ("InstrumentToTracker"),
// stored once, and any other is composed along the graph (inverses included), e.g.
// InstrumentToModel from InstrumentToTracker and ModelToTracker. `flexnav frames` composes the
// transform files that `register` writes with it; the scene (placing the instrument in the
// model) is to take its transform from here too, not from a loose matrix.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

class TransformGraph {
 public:
  /// `name` is "AToB"; the 4x4 maps A coordinates to B coordinates. Replaces an earlier A-B edge.
  void set(const std::string& name, const Eigen::Matrix4d& a_to_b);
  /// Composes "AToB" along the graph; throws std::invalid_argument if the frames are unknown
  /// or not connected.
  Eigen::Matrix4d get(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<std::string> frames() const;

  /// Splits "InstrumentToTracker" into {"Instrument", "Tracker"}; throws if there is no "To"
  /// between two capitalised names.
  static std::pair<std::string, std::string> split(const std::string& name);

 private:
  std::map<std::pair<std::string, std::string>, Eigen::Matrix4d> edges_;  // both directions
};

}  // namespace flexnav
