// `skewlab inspect`: a glTF file's nodes as a technical artist needs them: for every node its world
// matrix under glTF's own rule (the plain matrix chain, in double, from the file's local matrices)
// and under a policy (core's, on the TRS the hierarchy holds), the angles between its world axes,
// the skew and the determinant's sign; which nodes shear, the ancestor whose non-uniform scale does
// it and the node's own rotation; a lint exit code with --max-skew.
// It does NOT (yet) sample animations (--at / --sample) or read skins, and it changes no file.
#include "cli/inspect_command.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"
#include "cli/report.hpp"
#include "cli/scene_options.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/io/gltf/gltf_file.hpp>
#include <skewlab/transform.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

namespace skewlab::cli {
namespace {

// A node "shears" when its largest skew shows as at least 0.01° (the table's last decimal): a
// display rule, not a tolerance; smaller skews are round-off of composing matrices in double.
constexpr double kShownSkewDeg = 0.005;

template <class Scalar> double largestSkew(const BasisDiagnostics<Scalar>& d) {
  return std::max({std::abs(double(d.skewXYDeg)), std::abs(double(d.skewYZDeg)), std::abs(double(d.skewZXDeg))});
}

bool nonUniform(const Vec3<double>& s) {
  const double a = std::abs(s.x), b = std::abs(s.y), c = std::abs(s.z);
  return std::max({a, b, c}) - std::min({a, b, c}) > 1e-6 * std::max({a, b, c});  // 1e-6: a file's printed digits
}

/// The node's local scale as the file gives it (a matrix node: its decomposition's f k).
Vec3<double> localScale(const io::GltfNode& n) {
  const AffineDecomposition<double> d = affineDecompose(n.local);
  return d.status == DecomposeStatus::not_finite ? Vec3<double>(1.0) : d.f * d.k;
}

/// Why node i shears: the nearest ancestor with a non-uniform scale, and i's own rotation.
struct ShearCause {
  std::optional<NodeIndex> ancestor;
  Vec3<double> ancestorScale{1.0};
  double rotationDeg = 0.0;
  Vec3<double> rotationAxis{0.0, 0.0, 1.0};
};

ShearCause causeOf(const io::GltfFile& f, NodeIndex i) {
  const Hierarchy& h = f.scene.hierarchy;
  ShearCause c;
  for (NodeIndex a = h[i].parent; a != kNoParent; a = h[a].parent)
    if (nonUniform(localScale(f.nodes[static_cast<std::size_t>(a)]))) {
      c.ancestor = a;
      c.ancestorScale = localScale(f.nodes[static_cast<std::size_t>(a)]);
      break;
    }
  const Quat<double> q = glm::normalize(Quat<double>(h[i].local.rotation));
  c.rotationDeg = degrees(2.0 * std::acos(std::clamp(std::abs(q.w), 0.0, 1.0)));
  const Vec3<double> v(q.x, q.y, q.z);
  if (glm::length(v) > 0.0) c.rotationAxis = glm::normalize(v) * (q.w < 0.0 ? -1.0 : 1.0);
  return c;
}

std::string vec3Text(const Vec3<double>& v, int decimals) {
  return "(" + fixed(v.x, decimals) + ", " + fixed(v.y, decimals) + ", " + fixed(v.z, decimals) + ")";
}

template <class Scalar> std::string anglesText(const BasisDiagnostics<Scalar>& d) {
  return fixed(d.angleXYDeg, 2) + " " + fixed(d.angleYZDeg, 2) + " " + fixed(d.angleZXDeg, 2);
}

std::string pad(std::string s, std::size_t width) { return s.size() < width ? s + std::string(width - s.size(), ' ') : s + " "; }

}  // namespace

int runInspectCommand(std::vector<std::string> args) {
  std::optional<std::string> path;
  std::string policy = "trs";
  bool json = false;
  std::optional<double> maxSkew;
  Parser parser("skewlab inspect",
                "Reads a glTF 2.0 file (.gltf or .glb) and prints, for every node, the angles between its world\n"
                "axes, its skew and the sign of its determinant under glTF's own rule (the plain matrix chain\n"
                "world = parent * local, what every glTF viewer draws) and under --policy; it names the nodes that\n"
                "shear and why: the nearest ancestor with a non-uniform scale, and the node's own rotation.",
                "Exit codes: 0, 1 (the file cannot be read or is not valid glTF), 2 (usage), 3 (--max-skew exceeded).");
  parser.addPositional("FILE", path, "the .gltf or .glb file", "one file at a time");
  parser.addValue("--policy", [&](const std::string& v) { policy = checkPolicy(v); },
                  "the policy to compare with (default trs): " + policyNamesJoined(", "), "P");
  parser.addFlag("--json", json, "machine-readable output: the node fields of `skewlab world --json`, per rule");
  parser.addValue("--max-skew", [&](const std::string& v) { maxSkew = parseNumber(v, "--max-skew"); },
                  "exit 3 when any node's skew under glTF's chain is above DEG degrees (a lint for pipelines)", "DEG");
  if (!parser.parse(std::move(args))) return kExitOk;
  if (!path) throw UsageError("say which file: skewlab inspect FILE.gltf|FILE.glb");
  if (maxSkew && !(*maxSkew >= 0.0)) throw UsageError("--max-skew takes an angle of 0 degrees or more");

  const io::GltfLoadResult loaded = io::loadGltfFile(*path);
  if (!loaded.file) throw InputError(loaded.error);
  const io::GltfFile& f = *loaded.file;
  const Hierarchy& h = f.scene.hierarchy;
  const std::vector<Mat4<double>> chain = io::gltfChainWorlds(f);
  const WorldMatrices<float> underPolicy = makeScenePolicy(f.scene, policy)->evaluate(h);

  double worst = 0.0;
  std::vector<NodeIndex> shearing;
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  std::string table;
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const BasisDiagnostics<double> g = diagnoseBasis(chain[static_cast<std::size_t>(i)]);
    const BasisDiagnostics<float> p = diagnoseBasis(underPolicy.world[static_cast<std::size_t>(i)]);
    const double skew = largestSkew(g);
    worst = std::max(worst, std::isfinite(skew) ? skew : 0.0);
    const bool shears = skew >= kShownSkewDeg;
    if (shears) shearing.push_back(i);
    const io::GltfNode& n = f.nodes[static_cast<std::size_t>(i)];
    nlohmann::ordered_json node;
    node["name"] = h[i].name;
    node["parent"] = h[i].parent == kNoParent ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(h[h[i].parent].name);
    node["gltf_index"] = n.gltfIndex;
    node["local"] = n.fromMatrix ? "matrix" : "trs";
    node["world"] = jsonRows(chain[static_cast<std::size_t>(i)]);
    node.update(jsonDiagnostics(g));
    node["shears"] = shears;
    nlohmann::ordered_json under{{"world", jsonRows(underPolicy.world[static_cast<std::size_t>(i)])}};
    under.update(jsonDiagnostics(p));
    node[policy] = std::move(under);
    nodes.push_back(std::move(node));
    table += pad(h[i].name, 16) + pad(h[i].parent == kNoParent ? "-" : h[h[i].parent].name, 16) + pad(g.det < 0 ? "-" : "+", 5) +
             pad(anglesText(g), 22) + pad(fixed(skew, 2), 9) + pad(anglesText(p), 22) + fixed(largestSkew(p), 2) + "\n";
  }

  if (json) {
    nlohmann::ordered_json out;
    out["file"] = *path;
    out["rule"] = "chain";
    out["policy"] = policy;
    out["nodes"] = std::move(nodes);
    out["max_skew_deg"] = jsonNumber(worst);
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (NodeIndex i : shearing) names.push_back(h[i].name);
    out["shearing"] = std::move(names);
    std::cout << prettyJson(out);
  } else {
    std::cout << *path << ": " << h.size() << " nodes; glTF's chain (what viewers draw) and policy " << policy << "\n\n"
              << pad("node", 16) << pad("parent", 16) << pad("det", 5) << pad("chain: xy yz zx (deg)", 22) << pad("skew", 9)
              << pad(policy + ": xy yz zx", 22) << "skew\n"
              << table;
    for (const std::string& w : f.warnings) std::cout << "\nnote: " << w << "\n";
    if (shearing.empty()) std::cout << "\nno node shears under glTF's chain.\n";
    for (NodeIndex i : shearing) {
      const ShearCause c = causeOf(f, i);
      std::cout << "\n" << h[i].name << " shears by " << fixed(largestSkew(diagnoseBasis(chain[static_cast<std::size_t>(i)])), 2)
                << " deg: ";
      const NodeIndex parentIndex = h[i].parent;
      if (parentIndex != kNoParent && std::find(shearing.begin(), shearing.end(), parentIndex) != shearing.end())
        std::cout << "it inherits " << h[parentIndex].name << "'s shear";
      else if (c.ancestor)
        std::cout << "its rotation (" << fixed(c.rotationDeg, 2) << " deg about " << vec3Text(c.rotationAxis, 3) << ") under "
                  << h[*c.ancestor].name << "'s non-uniform scale " << vec3Text(c.ancestorScale, 3);
      else
        std::cout << "its own local matrix is skewed (no ancestor has a non-uniform scale)";
      if (f.nodes[static_cast<std::size_t>(i)].shearDropped > 0.0)
        std::cout << "; its matrix holds shear the TRS cannot (" << fixed(f.nodes[static_cast<std::size_t>(i)].shearDropped, 6) << ")";
      std::cout << ".\n";
    }
  }
  if (maxSkew && worst > *maxSkew) {
    std::cerr << "skewlab inspect: a node's skew (" << fixed(worst, 2) << " deg) is above --max-skew " << fixed(*maxSkew, 2) << "\n";
    return kExitSkewAboveLimit;
  }
  return kExitOk;
}

}  // namespace skewlab::cli
