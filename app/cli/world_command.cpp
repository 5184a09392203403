#include "cli/world_command.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"
#include "cli/report.hpp"
#include "cli/scene_options.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/policy.hpp>

#include <iostream>
#include <optional>

namespace skewlab::cli {
namespace {

nlohmann::ordered_json jsonNodes(const Hierarchy& h, const WorldMatrices<float>& world) {
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (NodeIndex i = 0; i < h.size(); ++i) {
    nlohmann::ordered_json n;
    n["name"] = h[i].name;
    n["parent"] = h[i].parent == kNoParent ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(h[h[i].parent].name);
    if (!h[i].inherit.empty()) n["inherit"] = h[i].inherit;
    n["world"] = jsonRows(world.world[i]);
    n.update(jsonDiagnostics(diagnoseBasis(world.world[i])));
    nodes.push_back(std::move(n));
  }
  return nodes;
}

void printNodes(std::ostream& out, const Hierarchy& h, const WorldMatrices<float>& world) {
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& n = h[i];
    out << n.name << (n.parent == kNoParent ? "  (root)" : "  (child of " + h[n.parent].name + ")")
        << (n.inherit.empty() ? "" : "  inherit " + n.inherit) << "\n";
    out << "  world " << textRows(world.world[i], "        ") << "\n";
    out << "  " << textDiagnostics(diagnoseBasis(world.world[i])) << "\n";
  }
}

}  // namespace

int runWorldCommand(std::vector<std::string> args) {
  SceneArguments given;
  bool json = false;
  Parser parser("skewlab world",
                "Evaluates a scene's hierarchy under one inheritance policy and prints, per node, its world\n"
                "matrix (column-vector convention: 4 rows, translation in the last column), the determinant\n"
                "of its linear part, its basis axis lengths and the angles between its axes.");
  addSceneOptions(parser, given, kSceneFlag | kModeFlag | kSetFlag | kSweepFlag);
  parser.addFlag("--json", json, "machine-readable output, full float precision");
  if (!parser.parse(std::move(args))) return kExitOk;

  Scene scene = sceneFromArguments(given);
  std::optional<SweepSpec> sweep;
  if (given.sweep) sweep = parseSweep(*given.sweep, scene);

  const std::string mode = effectiveMode(given.mode, scene);
  auto policy = makeScenePolicy(scene, mode);
  const int steps = sweep ? sweep->steps : 1;
  nlohmann::ordered_json jsonSteps = nlohmann::ordered_json::array();
  nlohmann::ordered_json jsonOut;
  for (int step = 0; step < steps; ++step) {
    if (sweep) setParameter(scene, sweep->parameter, {sweep->valueAt(step)});
    const WorldMatrices<float> matrices = policy->evaluate(scene.hierarchy);
    if (json) {
      if (sweep) {
        jsonSteps.push_back({{"step", step}, {"value", jsonNumber(sweep->valueAt(step))}, {"nodes", jsonNodes(scene.hierarchy, matrices)}});
      } else {
        jsonOut = {{"scene", scene.name}, {"mode", mode}, {"nodes", jsonNodes(scene.hierarchy, matrices)}};
      }
    } else {
      if (step == 0) std::cout << "scene " << scene.name << ", mode " << mode << "\n";
      if (sweep)
        std::cout << "\nstep " << step << ": " << sweep->parameter.text() << " = " << fixed(sweep->valueAt(step), 4) << "\n";
      printNodes(std::cout, scene.hierarchy, matrices);
    }
  }
  if (json) {
    if (sweep)
      jsonOut = {{"scene", scene.name}, {"mode", mode},
                 {"sweep", {{"parameter", sweep->parameter.text()}, {"from", sweep->from}, {"to", sweep->to}, {"steps", sweep->steps}}},
                 {"steps", std::move(jsonSteps)}};
    std::cout << prettyJson(jsonOut);
  }
  return kExitOk;
}

}  // namespace skewlab::cli
