// flexnav plan: a planned path from one kind of file to another (the colon midline JSON, a 3D
// Slicer curve markup, x,y,z CSV), resampled if asked: a CT midline made into a Slicer curve to
// review and edit there, and back.
#include <iostream>
#include <memory>

#include "core/geometry/polyline.h"
#include "io/files/input_paths.h"
#include "io/files/path_json.h"
#include "io/files/text_format.h"
#include "ui/cli/commands.h"

namespace flexnav {

namespace {

struct PlanOptions {
  std::string input, out;
  double spacing_mm = 0.0;
};

void runPlan(const PlanOptions& o) {
  refuseOutputOverInput(o.out);
  Polyline points = readPlannedPath(o.input);
  if (o.spacing_mm > 0.0) points = resampleUniform(points, o.spacing_mm);
  writePlannedPath(o.out, points);
  std::cout << formatted("wrote %s: %zu points, %.0f mm long\n", o.out.c_str(), points.size(),
                         cumulativeArcLength(points).back());
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* c = app.add_subcommand(
      "plan", "Write a planned path as another kind of file, by the output's name: .mrk.json (a 3D Slicer\n"
      "Curve markup, positions as given, LPS), .csv (x,y,z) or FlexNav's midline JSON; --spacing-mm\n"
      "resamples it evenly along its arc first (a CT midline has a point every 1 mm)");
  c->add_option("IN", o->input, "planned path: midline JSON, Slicer curve .mrk.json or x,y,z CSV")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "path file to write")->required();
  c->add_option("--spacing-mm", o->spacing_mm, "resample every this many mm along the path (0: as it is)")
      ->check(CLI::Range(0.0, 10000.0))->capture_default_str();
  c->callback([o] { runPlan(*o); });
}

}  // namespace flexnav
