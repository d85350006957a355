#pragma once
// Off-screen pictures of the instrument inside the patient's organ model (VTK pipeline: the
// organ mesh translucent, the instrument as a tube coloured by arc length, the sensors as beads).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

struct SceneFrame {
  std::vector<Eigen::Vector3d> centreline_mm;  // proximal to distal
  std::vector<Eigen::Vector3d> sensors_mm;
  std::vector<Eigen::Vector3d> reference_mm;  // optional: a thin white line (the true shape)
  std::string caption;
};

class SceneRenderer {
 public:
  /// `organ_mesh` is read with assimp; needs a display (see display_check.h).
  SceneRenderer(const std::string& organ_mesh, int width, int height, double tube_radius_mm);
  ~SceneRenderer();
  /// Renders one frame and writes it as PNG, atomically. Returns the number of non-background
  /// pixels, so a caller can refuse a blank picture.
  long render(const SceneFrame& frame, const std::string& png_path);

 private:
  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace flexnav
