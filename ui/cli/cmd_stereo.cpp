// flexnav stereo-calibrate, triangulate and simulate-stereo: the optical tracker (paper
// section 4: the base frame measured by a stereo camera).
#include <glob.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <cstdio>
#include <map>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "io/files/atomic_file.h"
#include "io/files/fiducials.h"
#include "io/files/text_format.h"
#include "io/vision/image_file.h"
#include "io/vision/stereo_calibration.h"
#include "io/vision/stereo_triangulation.h"
#include "io/sim/synthetic_stereo.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

std::vector<std::string> expandGlob(const std::string& pattern) {
  glob_t matches;
  std::vector<std::string> paths;
  if (::glob(pattern.c_str(), 0, nullptr, &matches) == 0)
    for (size_t i = 0; i < matches.gl_pathc; ++i) paths.emplace_back(matches.gl_pathv[i]);
  ::globfree(&matches);
  if (paths.empty()) throw std::invalid_argument("no files match '" + pattern + "'");
  return paths;  // glob sorts: left_03 pairs with right_03
}

// Boards have tens of corners a side; the size drives what the detector allocates, so it is
// bounded before anything is (100000x100000 once took 3.2 GB), and nothing may follow it (9x6x2).
constexpr int kMaxBoardCorners = 100;

cv::Size parseBoard(const std::string& text) {
  int cols = 0, rows = 0, used = 0;
  char x = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%n", &cols, &x, &rows, &used) != 3 || used != static_cast<int>(text.size()) ||
      (x != 'x' && x != 'X') || cols < 2 || rows < 2 || cols > kMaxBoardCorners || rows > kMaxBoardCorners)
    throw std::invalid_argument("--board must be COLUMNSxROWS of inner corners, 2 to 100 each, e.g. 9x6");
  return {cols, rows};
}

void runStereoCalibrate(const std::string& left_glob, const std::string& right_glob, const std::string& board,
                        double square_mm, bool charuco, double marker_mm, const std::string& out) {
  ChessboardSpec spec{parseBoard(board), square_mm};
  spec.charuco = charuco;
  spec.marker_mm = marker_mm;
  const std::vector<std::string> left = expandGlob(left_glob), right = expandGlob(right_glob);
  if (left.size() != right.size())
    throw std::invalid_argument(formatted("%zu left and %zu right images: they must pair up", left.size(), right.size()));
  std::vector<cv::Mat> l, r;
  for (size_t i = 0; i < left.size(); ++i) {
    l.push_back(readGrayImage(left[i]));
    r.push_back(readGrayImage(right[i]));
  }
  const StereoRig rig = calibrateStereo(l, r, spec);
  writeStereoRig(out, rig);
  std::cout << formatted("stereo calibration: %.3f px rms over %d of %zu pairs, baseline %.2f mm\n", rig.rms_px,
                         rig.pairs_used, left.size(), stereoBaseline_mm(rig));
  std::cout << "wrote " << out << "\n";
}

void runTriangulate(const std::string& stereo, const std::string& left, const std::string& right,
                    const std::string& markers, const std::string& out) {
  const StereoRig rig = readStereoRig(stereo);
  const MarkerKind kind = markers == "aruco" ? MarkerKind::kAruco : MarkerKind::kBlobs;
  const auto found = triangulateMarkers(observeMarkers(readGrayImage(left), readGrayImage(right), rig, kind), rig);
  if (found.empty()) throw std::invalid_argument("no " + markers + " markers seen in both images");
  FiducialSet set;
  for (const auto& m : found) {
    set.labels.push_back(m.label);
    set.points_mm.push_back(m.position_mm);
    std::cout << formatted("%-10s %9.2f %9.2f %9.2f mm  reprojection %.3f px\n", m.label.c_str(), m.position_mm.x(),
                           m.position_mm.y(), m.position_mm.z(), m.reprojection_rms_px);
  }
  writeFiducials(out, set);
  std::cout << "wrote " << out << " (" << found.size() << " markers, left camera frame)\n";
}

void writePair(const std::filesystem::path& dir, const std::string& stem, const RenderedPair& pair) {
  std::vector<unsigned char> bytes;
  for (const auto& [side, image] : {std::make_pair("left", pair.left), std::make_pair("right", pair.right)}) {
    cv::imencode(".png", image, bytes);
    writeFileAtomically((dir / (std::string(side) + "_" + stem + ".png")).string(), std::string(bytes.begin(), bytes.end()));
  }
}

void writeBoardPairs(const std::string& scene, int pairs, std::uint64_t seed, const std::string& out) {
  const std::filesystem::path dir = out;
  const StereoRig rig = syntheticRig();
  std::mt19937_64 rng(seed);
  if (scene == "chessboard") {
    for (int i = 0; i < pairs; ++i) writePair(dir, formatted("%02d", i), renderChessboard(rig, {9, 6}, 30.0, randomBoardPose(rng), 2.0, seed + i));
    std::cout << "wrote " << pairs << " chessboard pairs (9x6 inner corners, 30 mm squares) to " << out << "\n";
    return;
  }
  for (int i = 0; i < pairs; ++i) writePair(dir, formatted("%02d", i), renderCharuco(rig, {7, 5}, 35.0, randomBoardPose(rng), 2.0, seed + i));
  std::cout << "wrote " << pairs << " ChArUco pairs (7x5 inner corners, 35 mm squares, DICT_4X4_50) to " << out << "\n";
}

void writeMarkerPair(const std::string& scene, std::uint64_t seed, const std::string& out) {
  const std::filesystem::path dir = out;
  const StereoRig rig = syntheticRig();
  const std::vector<SyntheticMarker> markers = syntheticMarkerGrid();
  FiducialSet truth;
  for (const SyntheticMarker& m : markers) truth.points_mm.push_back(markerCentre(m));
  truth.labels = syntheticMarkerLabels(rig, markers, scene == "aruco" ? MarkerKind::kAruco : MarkerKind::kBlobs);
  writePair(dir, "00", scene == "aruco" ? renderArucoMarkers(rig, markers, 2.0, seed) : renderBlobs(rig, truth.points_mm, 5.0, 2.0, seed));
  writeFiducials((dir / "truth.csv").string(), truth);
  std::cout << "wrote a " << scene << " pair (6 markers about 1 m away) and truth.csv to " << out << "\n";
}

void runSimulateStereo(const std::string& scene, int pairs, std::uint64_t seed, const std::string& out) {
  prepareOutputFolder(out);
  writeStereoRig((std::filesystem::path(out) / "stereo_truth.json").string(), syntheticRig());
  if (scene == "chessboard" || scene == "charuco") return writeBoardPairs(scene, pairs, seed, out);
  writeMarkerPair(scene, seed, out);
}

using Options = std::map<std::string, std::string>;

void addStereoCalibrateCommand(CLI::App& app) {
  auto s = std::make_shared<Options>();
  auto square = std::make_shared<double>(0.0);
  auto marker = std::make_shared<double>(0.0);
  auto charuco = std::make_shared<bool>(false);
  CLI::App* cal = app.add_subcommand("stereo-calibrate", "Calibrate a stereo camera from chessboard or ChArUco image pairs (OpenCV)");
  cal->add_option("--left", (*s)["left"], "left images, a glob (quote it), e.g. 'cal/left_*.png'")->required();
  cal->add_option("--right", (*s)["right"], "right images, a glob; sorted names pair up")->required();
  cal->add_option("--board", (*s)["board"], "inner corners COLUMNSxROWS, e.g. 9x6")->required();
  cal->add_option("--square-mm", *square, "chessboard square size (mm)")->required()->check(CLI::Range(0.1, 1000.0));
  cal->add_flag("--charuco", *charuco, "a ChArUco board (DICT_4X4_50) instead of a plain chessboard");
  cal->add_option("--marker-mm", *marker, "ChArUco marker side (default 0.7 of the square)")->check(CLI::Range(0.07, 1000.0));
  cal->add_option("--out", (*s)["out"], "stereo.json to write")->required();
  cal->callback([s, square, charuco, marker] {
    runStereoCalibrate((*s)["left"], (*s)["right"], (*s)["board"], *square, *charuco, *marker, (*s)["out"]);
  });
}

void addTriangulateCommand(CLI::App& app) {
  auto t = std::make_shared<Options>();
  CLI::App* tri = app.add_subcommand("triangulate", "Fiducial markers in a stereo pair as labelled 3D points (mm, left camera frame)");
  tri->add_option("--stereo", (*t)["stereo"], "stereo.json from stereo-calibrate")->required()->check(CLI::ExistingFile);
  tri->add_option("--left", (*t)["left"], "left image")->required()->check(CLI::ExistingFile);
  tri->add_option("--right", (*t)["right"], "right image")->required()->check(CLI::ExistingFile);
  tri->add_option("--markers", (*t)["markers"], "aruco (DICT_4X4_50) or blobs (bright round markers)")
      ->required()->check(CLI::IsMember({"aruco", "blobs"}));
  tri->add_option("--out", (*t)["out"], "points file: .csv (label,x,y,z), .fcsv or .mrk.json")->required();
  tri->callback([t] { runTriangulate((*t)["stereo"], (*t)["left"], (*t)["right"], (*t)["markers"], (*t)["out"]); });
}

void addSimulateStereoCommand(CLI::App& app) {
  auto v = std::make_shared<Options>();
  auto pairs = std::make_shared<int>(8);
  auto seed = std::make_shared<std::uint64_t>(1);
  (*v)["scene"] = "aruco";
  CLI::App* sim = app.add_subcommand("simulate-stereo", "A virtual stereo camera: chessboard or ChArUco pairs to calibrate with, or a pair\n"
                                     "of ArUco or bright markers with their true positions (truth.csv)");
  sim->add_option("--scene", (*v)["scene"], "chessboard, charuco, aruco or blobs")
      ->check(CLI::IsMember({"chessboard", "charuco", "aruco", "blobs"}))->capture_default_str();
  sim->add_option("--pairs", *pairs, "chessboard pairs")->check(CLI::Range(3, 100))->capture_default_str();
  sim->add_option("--seed", *seed, "random seed")->capture_default_str();
  sim->add_option("--out", (*v)["out"], "output folder")->required();
  sim->callback([v, pairs, seed] { runSimulateStereo((*v)["scene"], *pairs, *seed, (*v)["out"]); });
}

}  // namespace

void addStereoCommands(CLI::App& app) {
  addStereoCalibrateCommand(app);
  addTriangulateCommand(app);
  addSimulateStereoCommand(app);
}

}  // namespace flexnav
