#pragma once
// Off-screen pictures of the instrument inside the patient's organ model (VTK pipeline: the
// organ meshes translucent inside a faint body outline, the plan as a line coloured ahead of the
// tip by the distance to go, the instrument as a tube coloured by arc length, the sensors as
// beads), from a fixed, following or the tip's own camera.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ui/render/frame_times.h"

namespace flexnav {

struct SceneInstant {
  std::vector<Eigen::Vector3d> centreline_mm;  // proximal to distal
  std::vector<Eigen::Vector3d> sensors_mm;
  std::vector<Eigen::Vector3d> reference_mm;  // optional: a thin white line (the true shape)
  std::string caption;
  bool warning = false;  // the caption in amber: the shape is not to be trusted
  double tip_plan_arc_mm = NAN;  // the tip's place along the plan: the plan ahead coloured by the distance to go
};

enum class CameraMode {
  kFixed,   // across the organs' thinnest extent (the coronal view of a colon), still
  kFollow,  // the same view direction, centred on the tip
  kTip,     // the endoscope's own view: from the tip along its last segment
};

struct SceneSettings {
  std::vector<std::string> meshes;        // organ and body meshes, read with assimp, translucent
  std::vector<Eigen::Vector3d> plan_mm;   // optional: the planned path, a line (grey behind the tip)
  int width = 1280, height = 960;
  double tube_radius_mm = 6.5;
  CameraMode camera = CameraMode::kFixed;
  std::vector<std::string> body_meshes;  // the body surface, a faint grey outline for context
};

class SceneRenderer {
 public:
  /// Needs a display (see display_check.h). Throws std::runtime_error for a mesh without triangles.
  explicit SceneRenderer(const SceneSettings& settings);
  ~SceneRenderer();
  /// Renders one instant into the (off-screen) window only.
  void draw(const SceneInstant& instant);
  /// Renders one instant; its picture is written as PNG (atomically), and into the video if one was
  /// started, on the writer's thread (ui/render/picture_writer.h) while the next frame renders. Throws
  /// the error of an earlier frame (a blank picture, a failed write). An empty `png_path`: the
  /// video's frame only.
  void render(const SceneInstant& instant, const std::string& png_path);

  /// Moves the points of organ mesh `organ` (the order of SceneSettings::meshes and of the file's
  /// points): a moving lumen. Throws std::invalid_argument for another count of points.
  void moveOrgan(size_t organ, const std::vector<Eigen::Vector3f>& points_mm);

  /// Also encodes every rendered frame into a video: .mp4 (H.264), .ogv (Ogg Theora) or .avi
  /// (Motion JPEG) by its name (ui/render/video_writer.h), written beside `path` and put in its
  /// place by finish() (a failed run leaves no half video).
  void startVideo(const std::string& path, double fps);
  /// Waits until every frame is written and places the video; throws the first frame's error.
  void finish();

  /// Where the last frame's time went (render()'s capture included).
  const FrameTimes& lastFrameTimes() const;

 private:
  void addInstrument(double tube_radius_mm);
  void setUpWindow(int width, int height);
  void addPlan(const std::vector<Eigen::Vector3d>& plan_mm);
  void placeInstrument(const SceneInstant& instant);
  void showArcRange(double length_mm);
  void showPlanAhead(double tip_plan_arc_mm);

  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace flexnav
