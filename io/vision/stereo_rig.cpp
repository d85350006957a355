#include "io/vision/stereo_rig.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/bounded_json.h"
#include "io/files/input_paths.h"

namespace flexnav {

namespace {

nlohmann::json matJson(const cv::Mat& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < m.rows; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols; ++c) row.push_back(m.at<double>(r, c));
    rows.push_back(row);
  }
  return rows;
}

cv::Mat matFrom(const nlohmann::json& j, int rows, int cols, const char* name) {
  if (!j.is_array() || static_cast<int>(j.size()) != rows) throw std::invalid_argument(std::string("'") + name + "' has the wrong shape");
  cv::Mat m(rows, cols, CV_64F);
  for (int r = 0; r < rows; ++r) {
    if (!j[r].is_array() || static_cast<int>(j[r].size()) != cols) throw std::invalid_argument(std::string("'") + name + "' has the wrong shape");
    for (int c = 0; c < cols; ++c) m.at<double>(r, c) = j[r][c].get<double>();
  }
  return m;
}

}  // namespace

void writeStereoRig(const std::string& path, const StereoRig& rig) {
  const nlohmann::json j = {{"rms_px", rig.rms_px},
                            {"image_size", {rig.image_size.width, rig.image_size.height}},
                            {"K_left", matJson(rig.K_left)}, {"D_left", matJson(rig.D_left)},
                            {"K_right", matJson(rig.K_right)}, {"D_right", matJson(rig.D_right)},
                            {"R", matJson(rig.R)}, {"T", matJson(rig.T)},
                            {"pairs_used", rig.pairs_used}, {"units", "mm"}};
  writeFileAtomically(path, j.dump(2) + "\n");
}

StereoRig readStereoRig(const std::string& path) {
  std::ifstream in = openInput(path);
  try {
    const nlohmann::json j = parseJson(in);
    StereoRig rig;
    rig.image_size = {j.at("image_size").at(0).get<int>(), j.at("image_size").at(1).get<int>()};
    rig.K_left = matFrom(j.at("K_left"), 3, 3, "K_left");
    rig.K_right = matFrom(j.at("K_right"), 3, 3, "K_right");
    rig.D_left = matFrom(j.at("D_left"), 1, static_cast<int>(j.at("D_left").at(0).size()), "D_left");
    rig.D_right = matFrom(j.at("D_right"), 1, static_cast<int>(j.at("D_right").at(0).size()), "D_right");
    rig.R = matFrom(j.at("R"), 3, 3, "R");
    rig.T = matFrom(j.at("T"), 3, 1, "T");
    rig.rms_px = j.value("rms_px", 0.0);
    rig.pairs_used = j.value("pairs_used", 0);
    return rig;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

double stereoBaseline_mm(const StereoRig& rig) { return cv::norm(rig.T); }

}  // namespace flexnav
