// flexnav orient and eval-orientation: each sensor's orientation (paper section 3 as the
// baseline "paper", FlexNav's AHRS as "ahrs") and the BROAD benchmark's error measures.
#include <filesystem>
#include <map>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/orientation/ahrs.h"
#include "core/orientation/ahrs_selection.h"
#include "core/orientation/field_report.h"
#include "core/orientation/orientation_error.h"
#include "core/orientation/orientation_paper.h"
#include "core/orientation/orientation_smoother.h"
#include "core/orientation/trajectory.h"
#include "core/sim/ahrs_test_cases.h"
#include "io/files/atomic_file.h"
#include "io/files/broad_trials.h"
#include "io/files/field_account_json.h"
#include "io/files/orientation_csv.h"
#include "io/files/text_format.h"
#include "ui/cli/commands.h"
#include "ui/cli/orientation_choice_report.h"

namespace flexnav {

namespace {

constexpr double kStillStart_s = 1.0;  // the paper's initial still period (eq. 2)

std::vector<Eigen::Quaterniond> orient(const std::vector<ImuSample>& samples, const std::string& method, bool smooth,
                                       FieldAccount* field = nullptr) {
  if (method == "paper") return paperOrientation(samples, samplesWithin(samples, kStillStart_s));
  return smooth ? smoothedOrientations(samples, {}, field) : ahrsOrientations(samples, {}, field);
}

std::string methodName(const std::string& method, bool smooth) { return smooth ? method + ", smoothed" : method; }

std::string errorLine(const std::string& name, const OrientationErrorRms& e) {
  return formatted("%-36s %8.2f %8.2f %8.2f %8d\n", name.c_str(), e.total_deg, e.heading_deg, e.inclination_deg, e.samples);
}

const char* kHeader = "trial                                   total  heading  inclin.  samples (RMS, deg)\n";

void runBatch(const std::string& folder, const std::string& method, bool smooth) {
  const std::vector<OrientationTrial> trials = readBroadTrials(folder);
  std::cout << "method " << methodName(method, smooth) << "\n" << kHeader;
  std::vector<OrientationErrorRms> errors;
  for (const OrientationTrial& t : trials) {
    errors.push_back(orientationErrorRms(orient(t.samples, method, smooth), t.reference, t.counts));
    std::cout << errorLine(t.name, errors.back()) << std::flush;
  }
  std::cout << errorLine("mean over " + std::to_string(trials.size()) + " trials", meanOrientationError(errors));
}

struct ChoiceOptions {
  bool loto = false, with_sim = false, smooth = false;
  std::string grid = "free";
};

void runChoice(const std::string& folder, const ChoiceOptions& options) {
  AhrsChoiceCases cases{readBroadTrials(folder), {}, {}};
  if (cases.trials.size() < 2) throw std::invalid_argument(folder + ": --loto needs at least 2 trials");
  if (options.with_sim) {
    cases.for_choosing = ahrsTestTrials(true);
    cases.held_out = ahrsTestTrials(false);
  }
  if (options.smooth) {
    cases.filter = OrientationFilter::kSmoother;
    std::cout << "scored through the replay smoother (--smooth)\n";
  }
  const std::vector<CandidateConstant> grid = options.grid == "wide" ? ahrsWideCandidateGrid() : ahrsCandidateGrid();
  const AhrsChoiceReport report = chooseAhrsSettings(cases, grid, {}, [](size_t done, size_t total) {
    std::cerr << "\rscored " << done << " of " << total << " sets" << (done == total ? "\n" : "") << std::flush;
  });
  printAhrsChoice(std::cout, cases, report, grid);
}

void runEvaluation(const std::string& estimate_csv, const std::string& reference_csv) {
  const OrientationReference ref = readOrientationReference(CsvTable::read(reference_csv));
  const auto estimate = readQuaternions(CsvTable::read(estimate_csv));
  std::cout << kHeader << errorLine(std::filesystem::path(reference_csv).stem().string(),
                                    orientationErrorRms(estimate, ref.orientation, ref.counts));
}

void runTrajectory(const std::string& input, const std::string& method, double still_s, const std::string& out) {
  const std::vector<ImuSample> samples = readNineAxis(CsvTable::read(input));
  const int still = samplesWithin(samples, still_s);
  const TrajectoryMethod m = method == "paper" ? TrajectoryMethod::kPaper
                             : method == "gyro" ? TrajectoryMethod::kExactGyro : TrajectoryMethod::kZeroVelocityUpdates;
  const std::vector<TrajectoryPoint> points = integrateTrajectory(samples, m, still);
  writeTrajectoryCsv(out, points);
  std::cout << formatted("%zu positions (%s); %.1f mm from the start at the end: double integration drifts, "
                         "see README\nwrote %s\n", points.size(), method.c_str(), endDistance_mm(points), out.c_str());
}

using Options = std::map<std::string, std::string>;

// The paper's method uses no magnetometer: no field entry.
nlohmann::json orientSummary(const Options& o, bool smooth, size_t samples, const FieldAccount& field) {
  const bool ahrs = o.at("method") == "ahrs";
  return {{"input", o.at("input")}, {"method", o.at("method")}, {"smoothed", smooth}, {"samples", samples},
          {"field", ahrs ? fieldAccountJson(field) : nlohmann::json(nullptr)}};
}

void runOrient(const Options& o, bool smooth) {
  if (smooth && o.at("method") != "ahrs") throw std::invalid_argument("--smooth goes with --method ahrs");
  const std::vector<ImuSample> samples = readNineAxis(CsvTable::read(o.at("input")));
  OutputFiles outputs;
  AtomicFile& out = outputs.add(o.at("out"));
  AtomicFile* summary = o.at("summary-out").empty() ? nullptr : &outputs.add(o.at("summary-out"));
  FieldAccount field;
  out.stream() << quaternionCsv(samples, orient(samples, o.at("method"), smooth, &field));
  if (summary) summary->stream() << orientSummary(o, smooth, samples.size(), field).dump(2) << "\n";
  outputs.commitAll();
  std::cout << samples.size() << " orientations (" << methodName(o.at("method"), smooth) << ")\nwrote " << o.at("out") << "\n";
  if (summary) std::cout << "wrote " << o.at("summary-out") << "\n";
  std::cerr << fieldWarning("", field);
}

void addOrientCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto smooth = std::make_shared<bool>(false);
  (*o)["method"] = "ahrs";
  CLI::App* c = app.add_subcommand("orient", "Orientation of one sensor (sensor to ENU) from 9-axis samples:\n"
                                   "ahrs (FlexNav's fusion) or paper (eqs. 3-4: gyro only, no drift correction)");
  c->add_option("--input", (*o)["input"], "CSV t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z (s, rad/s, m/s^2, uT)")
      ->required()->check(CLI::ExistingFile);
  c->add_option("--method", (*o)["method"], "ahrs or paper")->check(CLI::IsMember({"ahrs", "paper"}))->capture_default_str();
  c->add_option("--out", (*o)["out"], "CSV t,qw,qx,qy,qz, one row per input row")->required();
  c->add_option("--summary-out", (*o)["summary-out"], "also write a JSON summary: input, method, samples, and "
                "field: what the magnetometer did for the heading (seconds the field was used, set aside and why, "
                "a verdict: ok, offset_found, follows_sensor, disturbed, none, dead, saturated; docs/orientation.md)");
  c->add_flag("--smooth", *smooth, "the replay smoother: the AHRS run forward and backward over the whole series,\n"
              "its inclination from both (no low-pass lag), its heading the forward run's (docs/orientation.md)");
  c->callback([o, smooth] { runOrient(*o, *smooth); });
}

void addTrajectoryCommand(CLI::App& app) {
  auto tr = std::make_shared<Options>();
  auto still_s = std::make_shared<double>(1.0);
  (*tr)["method"] = "zupt";
  CLI::App* t = app.add_subcommand("trajectory", "Position of one sensor by double integration (paper eqs. 2, 5-9), in the\n"
                                   "sensor's start frame: paper (eq. 3-4 orientation), gyro (exact integration) or zupt (AHRS,\n"
                                   "velocity zeroed at rest). Drifts by metres within seconds with MEMS sensors");
  t->add_option("--input", (*tr)["input"], "CSV in the orient layout")->required()->check(CLI::ExistingFile);
  t->add_option("--method", (*tr)["method"], "paper, gyro or zupt")->check(CLI::IsMember({"paper", "gyro", "zupt"}))->capture_default_str();
  t->add_option("--still-s", *still_s, "length of the still start that gives gravity (eq. 2)")->check(CLI::Range(0.01, 3600.0))->capture_default_str();
  t->add_option("--out", (*tr)["out"], "CSV t,x_mm,y_mm,z_mm,at_rest")->required();
  t->callback([tr, still_s] { runTrajectory((*tr)["input"], (*tr)["method"], *still_s, (*tr)["out"]); });
}

void addChoiceOptions(CLI::App* ev, ChoiceOptions& c) {
  ev->add_flag("--loto", c.loto, "with --batch: choose the AHRS's free constants on a declared grid leaving one trial\n"
               "out: per trial its error with the constants chosen on the others, their mean, and the in-sample\n"
               "means of the defaults and of the set chosen on all trials");
  ev->add_option("--grid", c.grid, "with --loto: free (tau_mag_s, mag_delay_s, rest_s: 12 sets, a few seconds) or wide\n"
                 "(also rest_turn_deg, rest_field_sigmas: 108 sets, about a minute for 9 trials)")
      ->check(CLI::IsMember({"free", "wide"}))->capture_default_str();
  ev->add_flag("--smooth", c.smooth, "with --batch: score the replay smoother (orient --smooth) instead of the live AHRS;\n"
               "with --loto too: its constants chosen leaving one trial out");
  ev->add_flag("--with-sim", c.with_sim, "with --loto: simulated cases (magnets on and near the sensor, vibration, slow\n"
               "and fast turns) join every fold's choice, and as many others, held out of it, are scored");
}

void checkChoiceOptions(const Options& e, const ChoiceOptions& c) {
  if (c.loto && e.at("batch").empty()) throw std::invalid_argument("--loto needs --batch FOLDER");
  if (c.loto && e.at("method") != "ahrs") throw std::invalid_argument("--loto chooses the AHRS's constants: not with --method paper");
  if (!c.loto && (c.with_sim || c.grid != "free")) throw std::invalid_argument("--with-sim and --grid go with --loto");
  if (c.smooth && e.at("batch").empty()) throw std::invalid_argument("--smooth needs --batch FOLDER (or orient --smooth for one series)");
  if (c.smooth && e.at("method") != "ahrs") throw std::invalid_argument("--smooth goes with --method ahrs");
}

void addEvalOrientationCommand(CLI::App& app) {
  auto e = std::make_shared<Options>();
  auto choice = std::make_shared<ChoiceOptions>();
  (*e)["method"] = "ahrs";
  CLI::App* ev = app.add_subcommand("eval-orientation", "The BROAD benchmark's errors (total, heading, inclination RMS in\n"
                                    "degrees over movement samples) of an estimate against a trial's reference; --batch: run\n"
                                    "`orient` on every trial of a folder and print a table with the mean");
  ev->add_option("--estimate", (*e)["estimate"], "CSV t,qw,qx,qy,qz from orient")->check(CLI::ExistingFile);
  ev->add_option("--reference", (*e)["reference"], "the trial CSV (opt_qw..opt_qz, movement)")->check(CLI::ExistingFile);
  ev->add_option("--batch", (*e)["batch"], "folder of BROAD trial CSVs")->check(CLI::ExistingDirectory);
  ev->add_option("--method", (*e)["method"], "with --batch: ahrs or paper")->check(CLI::IsMember({"ahrs", "paper"}))->capture_default_str();
  addChoiceOptions(ev, *choice);
  ev->callback([e, choice] {
    checkChoiceOptions(*e, *choice);
    if (choice->loto) return runChoice((*e)["batch"], *choice);
    if (!(*e)["batch"].empty()) return runBatch((*e)["batch"], (*e)["method"], choice->smooth);
    if ((*e)["estimate"].empty() || (*e)["reference"].empty())
      throw std::invalid_argument("give --estimate and --reference, or --batch FOLDER");
    runEvaluation((*e)["estimate"], (*e)["reference"]);
  });
}

}  // namespace

void addOrientCommands(CLI::App& app) {
  addOrientCommand(app);
  addTrajectoryCommand(app);
  addEvalOrientationCommand(app);
}

}  // namespace flexnav
