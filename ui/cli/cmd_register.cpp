// flexnav register: fiducial registration (paper section 4, eqs. 10-13), rigid by default.
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/registration/registration.h"
#include "io/files/atomic_file.h"
#include "io/files/calibration_json.h"
#include "io/files/fiducials.h"
#include "io/files/text_format.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

struct RegisterOptions {
  std::string fixed, moving, mode = "rigid", out, targets;
  double fle_mm = 0.0;
};

nlohmann::json perLabel(const std::vector<std::string>& labels, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t i = 0; i < labels.size() && i < values.size(); ++i) j[labels[i]] = std::isfinite(values[i]) ? nlohmann::json(values[i]) : nlohmann::json();
  return j;
}

nlohmann::json matrixRows(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

// Brings the moving set into the fixed set's anatomical convention where both have one.
FiducialSet movingInFixedConvention(const FiducialSet& moving, const FiducialSet& fixed,
                                    std::vector<std::string>& warnings) {
  if (moving.convention != AnatomicalConvention::kNone && fixed.convention != AnatomicalConvention::kNone &&
      moving.convention != fixed.convention) {
    warnings.push_back("moving fiducials converted between LPS and RAS to match the fixed file");
    return inConvention(moving, fixed.convention);
  }
  return moving;
}

// The predicted TRE at the targets (or the fiducials' centroid) into `j`.
void addPredictedTre(const RegisterOptions& o, const MatchedFiducials& matched, RegistrationMode mode, nlohmann::json& j,
                     std::vector<std::string>& warnings) {
  const std::vector<Eigen::Vector3d> targets =
      o.targets.empty() ? std::vector<Eigen::Vector3d>{centroidOf(matched.moving)} : readFiducials(o.targets).points_mm;
  const PredictedTre tre = predictedTre(matched.moving, targets, o.fle_mm);
  j["tre_rms_mm"] = tre.rms_mm;
  j["tre_mm"] = tre.at_targets_mm;
  j["tre_at"] = o.targets.empty() ? "fiducial centroid" : o.targets;
  if (mode != RegistrationMode::kRigid) warnings.push_back("the predicted TRE assumes a rigid registration");
}

void runRegister(const RegisterOptions& o) {
  const RegistrationMode mode = registrationModeFromString(o.mode);
  const FiducialSet fixed = readFiducials(o.fixed);
  std::vector<std::string> warnings;
  const FiducialSet moving = movingInFixedConvention(readFiducials(o.moving), fixed, warnings);
  const MatchedFiducials matched = matchByLabel(moving, fixed);
  const RegistrationResult r = registerFiducials(matched.moving, matched.fixed, mode, matched.labels);
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());

  nlohmann::json j = {{"mode", toString(mode)},
                      {"matrix", matrixRows(r.moving_to_fixed)},
                      {"fre_rms_mm", r.fre_rms_mm},
                      {"residuals_mm", perLabel(matched.labels, r.residuals_mm)},
                      {"leave_one_out_mm", perLabel(matched.labels, r.leave_one_out_mm)},
                      {"fixed", o.fixed},
                      {"moving", o.moving},
                      {"date", utcNow()}};
  if (o.fle_mm > 0.0) addPredictedTre(o, matched, mode, j, warnings);
  j["warnings"] = warnings;
  writeFileAtomically(o.out, j.dump(2) + "\n");
  std::cout << formatted("%s registration of %zu fiducials: FRE %.3f mm rms", toString(mode).c_str(),
                         matched.labels.size(), r.fre_rms_mm);
  if (j.contains("tre_rms_mm")) std::cout << formatted(", predicted TRE %.3f mm rms", j["tre_rms_mm"].get<double>());
  std::cout << "\n";
  for (const auto& w : warnings) std::cout << "warning: " << w << "\n";
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void addRegisterCommand(CLI::App& app) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* c = app.add_subcommand(
      "register", "Register fiducials (matched by label) of a moving frame onto a fixed one: rigid (default),\n"
      "similarity, or the paper's affine least squares (eq. 13). Files: CSV label,x,y,z (mm), 3D Slicer\n"
      ".fcsv or .mrk.json. Writes the 4x4 moving-to-fixed matrix, FRE, residuals, leave-one-out errors\n"
      "and, with --fle-mm, the predicted TRE");
  c->add_option("--fixed", o->fixed, "fiducials in the fixed frame (e.g. tracker)")->required()->check(CLI::ExistingFile);
  c->add_option("--moving", o->moving, "the same fiducials in the moving frame (e.g. instrument, CT model)")
      ->required()->check(CLI::ExistingFile);
  c->add_option("--mode", o->mode, "rigid, similarity or affine")->check(CLI::IsMember({"rigid", "similarity", "affine"}))
      ->capture_default_str();
  c->add_option("--out", o->out, "transform JSON to write")->required();
  c->add_option("--fle-mm", o->fle_mm, "fiducial localisation error (RMS, mm): predicts the TRE")->check(CLI::Range(0.001, 100.0));
  c->add_option("--targets", o->targets, "target points (moving frame) for the predicted TRE; default: the fiducial centroid")
      ->check(CLI::ExistingFile)->needs("--fle-mm");
  c->callback([o] { runRegister(*o); });
}

}  // namespace flexnav
