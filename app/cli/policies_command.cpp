// `skewlab policies`: core's policy catalogue as a list, and the groups of policies that agree on a
// scene. Every matrix compared is core's (each policy evaluated by makePolicy on the scene); this file
// only measures differences and groups names.
#include "cli/policies_command.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"
#include "cli/report.hpp"
#include "cli/scene_options.hpp"

#include <skewlab/policy.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <optional>

namespace skewlab::cli {
namespace {

// Two policies are "the same on a scene" when every entry of every world matrix differs by at most
// kSameK float eps times max(1, the largest |entry| of the two). k = 64: the agreements the engines'
// documentation implies hold bit for bit (fbx-rsrs = blender-full = chain, maya-ssc = fbx-rrs,
// fbx-rrss = trs) or within 2 eps per level (unreal = trs with scales >= 0, docs/engines.md), so 16 eps
// on the 8 levels of `deep`; 64 is four times that. Policies that differ on the presets differ by
// 1e-4 and more (over 1e3 eps), and the output prints both the largest difference inside a group and
// the smallest between groups, so the margin on each scene can be read off.
constexpr float kSameK = 64.0f;

// Largest entry-wise difference of two evaluations, in units of eps * max(1, largest |entry|);
// infinity if any entry is not finite.
double differenceInEps(const WorldMatrices<float>& a, const WorldMatrices<float>& b) {
  double largestEntry = 1, largestDiff = 0;
  for (std::size_t n = 0; n < a.world.size(); ++n)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        const double x = a.world[n][c][r], y = b.world[n][c][r];
        if (!std::isfinite(x) || !std::isfinite(y)) return std::numeric_limits<double>::infinity();
        largestEntry = std::max({largestEntry, std::abs(x), std::abs(y)});
        largestDiff = std::max(largestDiff, std::abs(x - y));
      }
  return largestDiff / (double(std::numeric_limits<float>::epsilon()) * largestEntry);
}

struct Grouping {
  std::vector<std::vector<std::string>> groups;  // catalogue order inside and between groups
  double withinMaxEps = 0;                       // largest difference of two members of one group
  double betweenMinEps = std::numeric_limits<double>::infinity();  // smallest across groups
  std::vector<std::string> withOverrides;       // policies evaluated with the file's per-node inherit
};

// Every catalogue policy evaluated on the scene (with the nodes' inherit overrides where the policy
// accepts them), then grouped: the connected sets of the "within kSameK eps" relation.
Grouping groupPolicies(const Scene& scene) {
  const auto catalog = policyCatalog();
  std::vector<WorldMatrices<float>> worlds;
  Grouping g;
  for (const auto& info : catalog) {
    auto policy = makePolicy<float>(info.name);
    bool accepts = true;
    for (const auto& n : scene.hierarchy.nodes()) accepts = accepts && nodeInheritError(info.name, n.inherit).empty();
    if (accepts) {
      applyNodeInherit(*policy, scene.hierarchy);
      if (std::any_of(scene.hierarchy.nodes().begin(), scene.hierarchy.nodes().end(),
                      [](const auto& n) { return !n.inherit.empty(); }))
        g.withOverrides.emplace_back(info.name);
    }
    worlds.push_back(policy->evaluate(scene.hierarchy));
  }
  const std::size_t n = catalog.size();
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      d[i][j] = d[j][i] = differenceInEps(worlds[i], worlds[j]);
      if (d[i][j] <= kSameK) root[find(j)] = find(i);
    }
  std::vector<std::size_t> groupOf(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find(i);
    if (groupOf[r] == n) {
      groupOf[r] = g.groups.size();
      g.groups.emplace_back();
    }
    g.groups[groupOf[r]].emplace_back(catalog[i].name);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (find(i) == find(j)) g.withinMaxEps = std::max(g.withinMaxEps, d[i][j]);
      else g.betweenMinEps = std::min(g.betweenMinEps, d[i][j]);
    }
  return g;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& s : names) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string epsText(double v) { return std::isfinite(v) ? fixed(v, 1) : std::string("none"); }

}  // namespace

int runPoliciesCommand(std::vector<std::string> args) {
  SceneArguments given;
  bool json = false;
  Parser parser("skewlab policies",
                "Lists every inheritance policy: its engine (family), the engine's setting, the world matrix it\n"
                "computes (column vectors: W world, P parent world, node local (t, R, s)) and the source it was\n"
                "read from. With --scene, also evaluates every policy on that scene and prints the groups of\n"
                "policies that give the same world matrices there: every entry within 64 float eps of\n"
                "max(1, largest |entry|), grouped transitively; the largest difference inside a group and the\n"
                "smallest between groups are printed in the same units. A scene file's per-node \"inherit\" is\n"
                "applied to the policies of its family.");
  addSceneOptions(parser, given, kSceneFlag, "");
  parser.addFlag("--json", json, "machine-readable output");
  if (!parser.parse(std::move(args))) return kExitOk;
  std::optional<Scene> scene;
  std::optional<Grouping> grouping;
  if (given.scene) {
    scene = resolveScene(*given.scene);
    grouping = groupPolicies(*scene);
  }

  if (json) {
    nlohmann::ordered_json out;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& p : policyCatalog())
      rows.push_back({{"name", p.name}, {"engine", p.family}, {"setting", p.setting}, {"summary", p.summary},
                      {"formula", p.formula}, {"source", p.source}});
    out["policies"] = std::move(rows);
    if (grouping) {
      out["scene"] = scene->name;
      out["tolerance"] = {{"k", kSameK}, {"eps", std::numeric_limits<float>::epsilon()},
                          {"rule", "|a - b| <= k * eps * max(1, largest |entry|), every entry of every world matrix"}};
      out["groups"] = grouping->groups;
      out["within_group_max_eps"] = jsonNumber(grouping->withinMaxEps);
      out["between_groups_min_eps"] = jsonNumber(grouping->betweenMinEps);
      out["with_node_inherit"] = grouping->withOverrides;
    }
    std::cout << prettyJson(out);
    return kExitOk;
  }
  for (const auto& p : policyCatalog()) {
    std::cout << p.name << "  (" << p.family << ": " << p.setting << ")\n"
              << "  " << p.formula << "\n"
              << "  source: " << p.source << "\n";
  }
  if (grouping) {
    std::cout << "\ngroups on " << scene->name << " (same world matrices within " << fixed(kSameK, 0)
              << " float eps of max(1, |entry|)):\n";
    for (std::size_t i = 0; i < grouping->groups.size(); ++i)
      std::cout << "  " << i + 1 << ": " << joined(grouping->groups[i]) << "\n";
    std::cout << "largest difference inside a group: " << epsText(grouping->withinMaxEps)
              << " eps; smallest between groups: " << epsText(grouping->betweenMinEps) << " eps\n";
    if (!grouping->withOverrides.empty())
      std::cout << "with the file's per-node inherit: " << joined(grouping->withOverrides) << "\n";
  }
  return kExitOk;
}

}  // namespace skewlab::cli
