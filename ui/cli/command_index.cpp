#include "ui/cli/command_index.h"

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flexnav {

namespace {

constexpr int kNameColumn = 20;  // "eval-orientation" and two spaces either side

class IndexFormatter : public CLI::Formatter {
 public:
  explicit IndexFormatter(const CLI::App& app) : app_(app) {}

  std::string make_subcommands(const CLI::App*, CLI::AppFormatMode) const override {
    std::ostringstream out;
    std::string group;
    for (const CommandSummary& entry : commandIndex()) {
      if (!app_.get_subcommand_ptr(entry.name)) continue;  // built without VTK: no demo or render
      if (entry.group != group) out << "\n" << (group = entry.group) << ":\n";
      CLI::detail::format_help(out, entry.name, entry.summary, kNameColumn);
    }
    out << "\nflexnav CMD --help shows a subcommand's whole description and options.\n";
    return out.str();
  }

 private:
  const CLI::App& app_;
};

bool indexed(const std::string& name) {
  const auto& index = commandIndex();
  return std::any_of(index.begin(), index.end(), [&](const CommandSummary& e) { return e.name == name; });
}

}  // namespace

const std::vector<CommandSummary>& commandIndex() {
  static const std::vector<CommandSummary> index = {
      {"demo", "The demo and the simulator", "the whole system end to end on the embedded colon and scope"},
      {"simulate", "The demo and the simulator", "an IMU chain moving along a path, with its ground truth"},
      {"simulate-stereo", "The demo and the simulator", "a virtual stereo camera's image pairs, with their truth"},
      {"record", "Device and recording", "record a device's frame stream to a crash-safe recording"},
      {"info", "Device and recording", "describe a recording as JSON: frames, rate, gaps, damage"},
      {"replay", "Device and recording", "export a recording as IMU CSV or as a PLUS sequence (.seq.mha)"},
      {"digitize", "Device and recording", "read fiducial points from a 3D digitizer"},
      {"calibrate", "Calibration and orientation", "calibrate accelerometers, magnetometers, gyro bias"},
      {"stereo-calibrate", "Calibration and orientation", "calibrate a stereo camera from chessboard or ChArUco pairs"},
      {"orient", "Calibration and orientation", "one sensor's orientation from its 9-axis samples"},
      {"trajectory", "Calibration and orientation", "one sensor's position by double integration"},
      {"eval-orientation", "Calibration and orientation", "orientation errors against a BROAD trial"},
      {"shape", "Shape", "the instrument's shape over time from its IMU chain"},
      {"plan", "Shape", "convert a planned path (midline JSON, CSV, 3D Slicer curve)"},
      {"register", "Registration", "register fiducials of one frame onto another"},
      {"triangulate", "Registration", "fiducial markers in a stereo pair as 3D points"},
      {"frames", "Registration", "compose named transforms through the transform graph"},
      {"render", "Scene and interoperability", "replay a recording off-screen: pictures and video"},
      {"serve-igtl", "Scene and interoperability", "serve the live shape to 3D Slicer over OpenIGTLink"},
      {"import-mha", "Scene and interoperability", "read a PLUS sequence file's tracked tools"},
      {"mesh-info", "Scene and interoperability", "parts, points, triangles and bounds of a mesh"},
  };
  return index;
}

void applyCommandIndex(CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands({}))
    if (!indexed(sub->get_name()))
      throw std::logic_error("flexnav: subcommand " + sub->get_name() + " is missing from the command index");
  app.formatter(std::make_shared<IndexFormatter>(app));  // after the subcommands: theirs stays CLI11's
}

}  // namespace flexnav
