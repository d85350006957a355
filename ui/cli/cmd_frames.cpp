// flexnav frames: compose named transforms through the transform graph, e.g. InstrumentToModel from
// InstrumentToTracker (cradle fiducials) and ModelToTracker (skin fiducials on patient and CT).
#include <iostream>
#include <memory>

#include "core/registration/transform_graph.h"
#include "io/files/text_format.h"
#include "io/files/transform_json.h"
#include "ui/cli/commands.h"

namespace flexnav {

void addFramesCommand(CLI::App& app) {
  auto given = std::make_shared<std::vector<std::string>>();
  auto wanted = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("frames", "Compose transforms named FromToTo through the transform graph (inverses included):\n"
                                   "  flexnav frames --set InstrumentToTracker=T_i.json --set ModelToTracker=T_m.json\n"
                                   "                 --get InstrumentToModel --out T.json");
  c->add_option("--set", *given, "NAME=FILE: a transform file from register (repeat)")->required();
  c->add_option("--get", *wanted, "the transform wanted, e.g. InstrumentToModel")->required();
  c->add_option("--out", *out, "transform JSON to write")->required();
  c->callback([given, wanted, out] {
    TransformGraph graph;
    for (const auto& item : *given) {
      const auto [name, path] = splitNamedFile(item, "--set");
      graph.set({name, readTransformJson(path)});
    }
    const NamedTransform composed = graph.get(*wanted);
    writeTransformJson(*out, composed);
    const Eigen::Matrix4d& t = composed.matrix;
    for (int r = 0; r < 4; ++r) std::cout << formatted("%12.6f %12.6f %12.6f %12.4f\n", t(r, 0), t(r, 1), t(r, 2), t(r, 3));
    std::cout << "wrote " << *out << "\n";
  });
}

}  // namespace flexnav
