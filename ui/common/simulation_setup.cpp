#include "ui/common/simulation_setup.h"

#include <sstream>
#include <stdexcept>

#include "core/sim/handle_twist.h"
#include "core/sim/scenarios.h"
#include "io/files/instrument_json.h"
#include "io/files/path_json.h"
#include "ui/common/progress.h"
#include "ui/common/resource_paths.h"

namespace flexnav {

void addSimulationOptions(CLI::App& c, SimulationOptions& o) {
  c.add_option("--scenario", o.scenario, "insertion: follow-the-leader along the path; "
               "cradle: a straight instrument bending in its cradle; calibration: the straight chain turned "
               "through orientations spread over the sphere, holding still in each")
      ->check(CLI::IsMember({"insertion", "cradle", "calibration"}))->capture_default_str();
  c.add_option("--instrument", o.instrument_path, "instrument config JSON (default: the demo colonoscope)")
      ->check(CLI::ExistingFile);
  c.add_option("--path", o.path_path, "planned path JSON {\"points\": [[x,y,z],...]} in mm "
               "(default: the demo colon midline)")->check(CLI::ExistingFile);
  c.add_option("--seconds", o.seconds, "duration (s); at least 10 for a simulated scenario")
      ->check(CLI::Range(0.1, 3600.0))->capture_default_str();
  c.add_option("--rate", o.settings.rate_hz, "sample rate (Hz)")->check(CLI::Range(1.0, 4000.0))->capture_default_str();
  c.add_option("--seed", o.settings.seed, "random seed (same seed, same data)")->capture_default_str();
  c.add_option("--noise", o.noise, "sensor errors: datasheet (ICM-20948 class) or none")
      ->check(CLI::IsMember({"datasheet", "none"}))->capture_default_str();
  c.add_option("--min-bend-radius-mm", o.min_bend_radius_mm, "sharpest bend the instrument takes")
      ->check(CLI::Range(5.0, 1000.0))->capture_default_str();
  c.add_option("--field-uT", o.settings.earth.field_uT, "Earth field magnitude (uT)")
      ->check(CLI::Range(1.0, 200.0))->capture_default_str();
  c.add_option("--dip-deg", o.settings.earth.dip_deg, "Earth field dip angle (deg, + = down)")
      ->check(CLI::Range(-90.0, 90.0))->capture_default_str();
  c.add_option("--truth-every-ms", o.truth_every_ms, "truth centreline sampling interval (ms)")
      ->check(CLI::Range(1.0, 1e6))->capture_default_str();
  c.add_option("--bend-further", o.bend_further, "insertion: the path from 150 to 550 mm bends by this much more "
               "(0.3 = 30 % more curvature) between 40 % and 60 % of the run, as a loop pushing the sigmoid")
      ->check(CLI::Range(-0.9, 1.0))->capture_default_str();
  c.add_option("--twist", o.twist, "insertion: handle = the handle twisted as endoscopists do (seeded drifts of "
               "0.5-5 deg/s and turns of up to 90 deg at up to 30 deg/s, within +-90 deg), none = never twisted")
      ->check(CLI::IsMember({"handle", "none"}))->capture_default_str();
  c.add_option("--entry-pitch-deg", o.entry_pitch_deg, "insertion: turn the path about its start so that its first "
               "50 mm point this far from horizontal (negative: down; e.g. -65 for a steep entry; default: as it is)")
      ->check(CLI::Range(-89.0, 89.0));
  c.add_option("--loop-bulge-mm", o.loop_bulge_mm, "insertion: a loop forms: a stretch of the colon is pushed this far "
               "sideways (its ends staying put), the path lengthens and the tip lags the shaft (e.g. 60; 0: no loop)")
      ->check(CLI::Range(0.0, 500.0))->capture_default_str();
  c.add_option("--loop-stretch-mm", o.loop_stretch_mm, "insertion: the loop's stretch of path, FROM TO (mm of path arc)")
      ->expected(2)->check(CLI::Range(0.0, 1e5))->capture_default_str();
  c.add_option("--loop-times-s", o.loop_times_s, "insertion: the loop starts, peaks and has relaxed to half by, "
               "START PEAK RELAXED (s; default 1/3, 0.48 and 0.75 of --seconds)")
      ->expected(3)->check(CLI::Range(0.0, 3600.0));
}

namespace {

LoopFormation loopOf(const SimulationOptions& o) {
  const std::vector<double> times = o.loop_times_s.empty()
      ? std::vector<double>{o.seconds / 3.0, 0.48 * o.seconds, 0.75 * o.seconds} : o.loop_times_s;
  if (times.back() > o.seconds) throw std::invalid_argument("--loop-times-s must lie within --seconds");
  return LoopFormation{o.loop_stretch_mm[0], o.loop_stretch_mm[1], o.loop_bulge_mm, times[0], times[1], times[2], 0.5};
}

std::string loopDescription(const LoopFormation& loop) {
  std::ostringstream text;
  text << "the path from " << loop.from_mm << " to " << loop.to_mm << " mm bulges " << loop.bulge_mm
       << " mm sideways between " << loop.start_s << " and " << loop.peak_s << " s, relaxing to half by "
       << loop.relaxed_s << " s";
  return text.str();
}

}  // namespace

PreparedSimulation prepareSimulation(const SimulationOptions& o) {
  // The scenarios need time for their still start and their motion.
  if (o.seconds < 10.0) throw std::invalid_argument("--seconds must be at least 10 for a scenario simulation");
  if (o.loop_bulge_mm > 0.0 && o.scenario != "insertion")
    throw std::invalid_argument("--loop-bulge-mm needs --scenario insertion");
  PreparedSimulation sim;
  sim.instrument = readInstrumentJson(
      o.instrument_path.empty() ? resourcePath("instruments/demo_colonoscope.json") : o.instrument_path);
  sim.settings = o.settings;
  sim.settings.mems = o.noise == "none" ? MemsSpec::ideal() : MemsSpec::icm20948();
  sim.settings.centreline_every_s = o.truth_every_ms / 1000.0;
  checkSimulationBound(o.seconds, sim.instrument, sim.settings);  // before the scenario is fitted to the instrument
  std::ostringstream text;
  text.precision(4);
  if (o.scenario == "insertion") {
    const std::string path = o.path_path.empty()
        ? resourcePath("anatomy/EdinGCA_3D_00090/large_intestine_path.json") : o.path_path;
    const Polyline midline = std::isnan(o.entry_pitch_deg) ? readPathJson(path) : withEntryPitch(readPathJson(path), o.entry_pitch_deg);
    InsertionScenario scenario = makeInsertionScenario(midline, sim.instrument, o.seconds, o.min_bend_radius_mm);
    text << "insertion along " << path << ", fitted to a " << scenario.path.min_bend_radius_mm
         << " mm minimum bend radius (midline deviation rms " << scenario.path.rms_deviation_mm
         << " mm, max " << scenario.path.max_deviation_mm << " mm); tip to "
         << scenario.final_tip_depth_mm << " mm deep";
    if (o.loop_bulge_mm > 0.0) {
      if (o.bend_further != 0.0) throw std::invalid_argument("--loop-bulge-mm and --bend-further cannot be combined");
      auto loop = makeLoopFormingInsertionScenario(scenario, sim.instrument, o.seconds, loopOf(o));
      sim.loop = loop.get();
      text << "; a loop forms: " << loopDescription(loop->loop());
      sim.motion = std::move(loop);
    } else if (o.bend_further == 0.0) {
      sim.motion = std::move(scenario.motion);
    } else {
      const PathDeformation deformation{150.0, 550.0, o.bend_further, 0.4 * o.seconds, 0.6 * o.seconds};
      sim.motion = makeDeformingInsertionScenario(scenario, sim.instrument, o.seconds, deformation);
      text << "; the path from 150 to 550 mm bends " << 100.0 * o.bend_further << " % further between "
           << deformation.start_s << " and " << deformation.end_s << " s";
    }
    if (!std::isnan(o.entry_pitch_deg)) text << "; the path turned to enter " << o.entry_pitch_deg << " deg from horizontal";
    if (o.twist == "handle") {
      sim.motion = std::make_unique<TwistedMotion>(std::move(sim.motion), handleTwistProfile(o.seconds, o.settings.seed));
      text << "; the handle twisted (seeded, within +-90 deg)";
    }
  } else if (o.scenario == "cradle") {
    sim.motion = makeCradleScenario(sim.instrument, o.seconds, o.min_bend_radius_mm, o.settings.seed);
    text << "cradle bending, base at the instrument's base pose";
  } else {
    auto tumble = makeCalibrationScenario(sim.instrument, o.seconds, o.settings.seed);
    text << "calibration: " << tumble->orientations() << " orientations with 2 s still holds";
    sim.motion = std::move(tumble);
  }
  sim.description = text.str();
  return sim;
}

SimulationResult runWithProgress(const PreparedSimulation& sim) {
  return simulateChain(*sim.motion, sim.instrument, sim.settings, terminalProgress("simulating"));
}

}  // namespace flexnav
