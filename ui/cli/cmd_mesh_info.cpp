// flexnav mesh-info: what a mesh file holds, as JSON.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/files/triangle_mesh.h"
#include "ui/cli/commands.h"

namespace flexnav {

void addMeshInfoCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("mesh-info", "Print parts, points, triangles and bounds of a mesh "
                                   "(STL, OBJ, PLY, glTF, ... via assimp) as JSON");
  c->add_option("FILE", *file, "mesh file")->required()->check(CLI::ExistingFile);
  c->callback([file] {
    const TriangleMesh mesh = readTriangleMesh(*file);
    const Eigen::Vector3f lo = mesh.boundsMin(), hi = mesh.boundsMax();
    const nlohmann::json j = {{"parts", mesh.parts},
                              {"points", mesh.points.size()},
                              {"triangles", mesh.triangles.size()},
                              {"bounds", {lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z()}}};
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace flexnav
