// `skewlab inspect`: a glTF file's nodes as a technical artist needs them: for every node its world
// matrix under glTF's own rule (the plain matrix chain, in double, from the file's local matrices)
// and under a policy (core's, on the TRS the hierarchy holds), the angles between its world axes,
// the skew and the determinant's sign; which nodes shear, the ancestor whose non-uniform scale does
// it and the node's own rotation; a lint exit code with --max-skew. An animation is read at one time
// (--at T) or sampled (--sample N: N evenly spaced times over its key range; every node's largest
// skew and when).
// It does NOT (yet) read skins, and it changes no file.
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

/// A local matrix's scale (its decomposition's f k).
Vec3<double> localScale(const Mat4<double>& local) {
  const AffineDecomposition<double> d = affineDecompose(local);
  return d.status == DecomposeStatus::not_finite ? Vec3<double>(1.0) : d.f * d.k;
}

/// Why node i shears: the nearest ancestor with a non-uniform scale, and i's own rotation.
struct ShearCause {
  std::optional<NodeIndex> ancestor;
  Vec3<double> ancestorScale{1.0};
  double rotationDeg = 0.0;
  Vec3<double> rotationAxis{0.0, 0.0, 1.0};
};

ShearCause causeOf(const Hierarchy& h, const std::vector<Mat4<double>>& locals, NodeIndex i) {
  ShearCause c;
  for (NodeIndex a = h[i].parent; a != kNoParent; a = h[a].parent)
    if (const Vec3<double> scale = localScale(locals[static_cast<std::size_t>(a)]); nonUniform(scale)) {
      c.ancestor = a;
      c.ancestorScale = scale;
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

/// One pose of the file: its local matrices (as glTF's chain reads them), the scene the policy
/// evaluates, and both rules' world matrices.
struct Pose {
  std::vector<Mat4<double>> locals;
  Scene scene;
  std::vector<Mat4<double>> chain;
  WorldMatrices<float> policy;
};

Pose evaluatePose(const io::GltfFile& f, const io::GltfAnimation* animation, double t, const std::string& policy) {
  Pose p;
  if (animation != nullptr) {
    io::GltfPose sampled = io::sampleGltfPose(f, *animation, t);
    p.scene = io::gltfPoseScene(f, sampled);
    p.locals = std::move(sampled.locals);
  } else {
    p.scene = f.scene;
    for (const io::GltfNode& n : f.nodes) p.locals.push_back(n.local);
  }
  p.chain = io::gltfChainWorlds(f, p.locals);
  p.policy = makeScenePolicy(p.scene, policy)->evaluate(p.scene.hierarchy);
  return p;
}

/// "B shears by 12.34 deg: ..." for node i of the pose.
std::string shearSentence(const Pose& p, NodeIndex i, bool parentShears, double dropped) {
  const Hierarchy& h = p.scene.hierarchy;
  const ShearCause c = causeOf(h, p.locals, i);
  std::string s = h[i].name + " shears by " + fixed(largestSkew(diagnoseBasis(p.chain[static_cast<std::size_t>(i)])), 2) + " deg: ";
  if (parentShears) s += "it inherits " + h[h[i].parent].name + "'s shear";
  else if (c.ancestor)
    s += "its rotation (" + fixed(c.rotationDeg, 2) + " deg about " + vec3Text(c.rotationAxis, 3) + ") under " + h[*c.ancestor].name +
         "'s non-uniform scale " + vec3Text(c.ancestorScale, 3);
  else s += "its own local matrix is skewed (no ancestor has a non-uniform scale)";
  if (dropped > 0.0) s += "; its matrix holds shear the TRS cannot (" + fixed(dropped, 6) + ")";
  return s + ".";
}

struct InspectOptions {
  std::string path;
  std::string policy = "trs";
  bool json = false;
  std::optional<double> maxSkew;
  std::optional<double> at;
  std::optional<int> samples;
  std::optional<std::string> animation;
};

/// The table (or JSON) of one pose; returns the largest skew under glTF's chain.
double reportPose(const io::GltfFile& f, const Pose& pose, const InspectOptions& o, const std::string& when) {
  const Hierarchy& h = pose.scene.hierarchy;
  double worst = 0.0;
  std::vector<NodeIndex> shearing;
  std::vector<bool> shears(static_cast<std::size_t>(h.size()), false);
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  std::string table;
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const BasisDiagnostics<double> g = diagnoseBasis(pose.chain[static_cast<std::size_t>(i)]);
    const BasisDiagnostics<float> p = diagnoseBasis(pose.policy.world[static_cast<std::size_t>(i)]);
    const double skew = largestSkew(g);
    worst = std::max(worst, std::isfinite(skew) ? skew : 0.0);
    if (skew >= kShownSkewDeg) {
      shears[static_cast<std::size_t>(i)] = true;
      shearing.push_back(i);
    }
    const io::GltfNode& n = f.nodes[static_cast<std::size_t>(i)];
    nlohmann::ordered_json node;
    node["name"] = h[i].name;
    node["parent"] = h[i].parent == kNoParent ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(h[h[i].parent].name);
    node["gltf_index"] = n.gltfIndex;
    node["local"] = n.fromMatrix ? "matrix" : "trs";
    node["world"] = jsonRows(pose.chain[static_cast<std::size_t>(i)]);
    node.update(jsonDiagnostics(g));
    node["shears"] = bool(shears[static_cast<std::size_t>(i)]);
    nlohmann::ordered_json under{{"world", jsonRows(pose.policy.world[static_cast<std::size_t>(i)])}};
    under.update(jsonDiagnostics(p));
    node[o.policy] = std::move(under);
    nodes.push_back(std::move(node));
    table += pad(h[i].name, 16) + pad(h[i].parent == kNoParent ? "-" : h[h[i].parent].name, 16) + pad(g.det < 0 ? "-" : "+", 5) +
             pad(anglesText(g), 22) + pad(fixed(skew, 2), 9) + pad(anglesText(p), 22) + fixed(largestSkew(p), 2) + "\n";
  }
  if (o.json) {
    nlohmann::ordered_json out;
    out["file"] = o.path;
    out["rule"] = "chain";
    out["policy"] = o.policy;
    if (o.at) {
      out["animation"] = *o.animation;
      out["time_s"] = jsonNumber(*o.at);
    }
    out["nodes"] = std::move(nodes);
    out["max_skew_deg"] = jsonNumber(worst);
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (NodeIndex i : shearing) names.push_back(h[i].name);
    out["shearing"] = std::move(names);
    std::cout << prettyJson(out);
    return worst;
  }
  std::cout << o.path << ": " << h.size() << " nodes" << when << "; glTF's chain (what viewers draw) and policy " << o.policy << "\n\n"
            << pad("node", 16) << pad("parent", 16) << pad("det", 5) << pad("chain: xy yz zx (deg)", 22) << pad("skew", 9)
            << pad(o.policy + ": xy yz zx", 22) << "skew\n"
            << table;
  for (const std::string& w : f.warnings) std::cout << "\nnote: " << w << "\n";
  if (!o.at && !f.animations.empty())
    std::cout << "\nnote: the rest pose; the file has " << f.animations.size() << " animation(s) (first: \"" << f.animations.front().name
              << "\"): --at T or --sample N reads them\n";
  if (shearing.empty()) std::cout << "\nno node shears under glTF's chain.\n";
  for (NodeIndex i : shearing) {
    const bool parentShears = h[i].parent != kNoParent && shears[static_cast<std::size_t>(h[i].parent)];
    std::cout << "\n" << shearSentence(pose, i, parentShears, f.nodes[static_cast<std::size_t>(i)].shearDropped) << "\n";
  }
  return worst;
}

/// --sample N: every node's largest skew over N evenly spaced times, and when; returns the largest.
double reportSamples(const io::GltfFile& f, const io::GltfAnimation& a, const InspectOptions& o) {
  const int n = a.end > a.start ? *o.samples : 1;
  const auto timeOf = [&](int j) { return n == 1 ? a.start : a.start + (a.end - a.start) * j / (n - 1); };
  const std::size_t count = f.nodes.size();
  std::vector<double> chainMax(count, 0.0), chainAt(count, a.start), policyMax(count, 0.0), policyAt(count, a.start);
  std::vector<int> chainSample(count, 0);  // the sample of chainMax, whose pose explains the shear
  for (int j = 0; j < n; ++j) {
    const Pose pose = evaluatePose(f, &a, timeOf(j), o.policy);
    for (std::size_t i = 0; i < count; ++i) {
      const double g = largestSkew(diagnoseBasis(pose.chain[i]));
      const double p = largestSkew(diagnoseBasis(pose.policy.world[i]));
      if (std::isfinite(g) && g > chainMax[i]) chainMax[i] = g, chainAt[i] = timeOf(j), chainSample[i] = j;
      if (std::isfinite(p) && p > policyMax[i]) policyMax[i] = p, policyAt[i] = timeOf(j);
    }
  }
  const Hierarchy& h = f.scene.hierarchy;
  const double worst = count == 0 ? 0.0 : *std::max_element(chainMax.begin(), chainMax.end());
  if (o.json) {
    nlohmann::ordered_json out;
    out["file"] = o.path;
    out["rule"] = "chain";
    out["policy"] = o.policy;
    out["animation"] = a.name;
    out["samples"] = n;
    out["start_s"] = jsonNumber(a.start);
    out["end_s"] = jsonNumber(a.end);
    nlohmann::ordered_json nodes = nlohmann::ordered_json::array(), shearing = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < count; ++i) {
      const auto k = static_cast<NodeIndex>(i);
      nlohmann::ordered_json node;
      node["name"] = h[k].name;
      node["parent"] = h[k].parent == kNoParent ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(h[h[k].parent].name);
      node["max_skew_deg"] = jsonNumber(chainMax[i]);
      node["max_skew_time_s"] = jsonNumber(chainAt[i]);
      node[o.policy] = {{"max_skew_deg", jsonNumber(policyMax[i])}, {"max_skew_time_s", jsonNumber(policyAt[i])}};
      nodes.push_back(std::move(node));
      if (chainMax[i] >= kShownSkewDeg) shearing.push_back(h[k].name);
    }
    out["nodes"] = std::move(nodes);
    out["max_skew_deg"] = jsonNumber(worst);
    out["shearing"] = std::move(shearing);
    std::cout << prettyJson(out);
    return worst;
  }
  std::cout << o.path << ": " << count << " nodes; animation \"" << a.name << "\" sampled at " << n << " times from " << fixed(a.start, 3)
            << " to " << fixed(a.end, 3) << " s; glTF's chain and policy " << o.policy << "\n\n"
            << pad("node", 16) << pad("parent", 16) << pad("chain: max skew", 16) << pad("at (s)", 9) << pad(o.policy + ": max skew", 16)
            << "at (s)\n";
  for (std::size_t i = 0; i < count; ++i) {
    const auto k = static_cast<NodeIndex>(i);
    std::cout << pad(h[k].name, 16) << pad(h[k].parent == kNoParent ? "-" : h[h[k].parent].name, 16) << pad(fixed(chainMax[i], 2), 16)
              << pad(fixed(chainAt[i], 3), 9) << pad(fixed(policyMax[i], 2), 16) << fixed(policyAt[i], 3) << "\n";
  }
  // Each shearing node is explained from the pose of its worst sample. Every such pose is evaluated
  // once, however many nodes share it; the sentences are then printed in node order.
  std::vector<std::string> sentences(count);
  std::vector<std::vector<std::size_t>> bySample(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < count; ++i)
    if (chainMax[i] >= kShownSkewDeg) bySample[static_cast<std::size_t>(chainSample[i])].push_back(i);
  for (int j = 0; j < n; ++j) {
    if (bySample[static_cast<std::size_t>(j)].empty()) continue;
    const Pose pose = evaluatePose(f, &a, timeOf(j), o.policy);
    for (std::size_t i : bySample[static_cast<std::size_t>(j)]) {
      const auto k = static_cast<NodeIndex>(i);
      const bool parentShears = h[k].parent != kNoParent && largestSkew(diagnoseBasis(pose.chain[static_cast<std::size_t>(h[k].parent)])) >= kShownSkewDeg;
      sentences[i] = "at t = " + fixed(chainAt[i], 3) + " s: " + shearSentence(pose, k, parentShears, f.nodes[i].shearDropped);
    }
  }
  bool any = false;
  for (const std::string& sentence : sentences)
    if (!sentence.empty()) {
      any = true;
      std::cout << "\n" << sentence << "\n";
    }
  if (!any) std::cout << "\nno node shears under glTF's chain at any sampled time.\n";
  return worst;
}

}  // namespace

int runInspectCommand(std::vector<std::string> args) {
  InspectOptions o;
  std::optional<std::string> path;
  Parser parser("skewlab inspect",
                "Reads a glTF 2.0 file (.gltf or .glb) and prints, for every node, the angles between its world\n"
                "axes, its skew and the sign of its determinant under glTF's own rule (the plain matrix chain\n"
                "world = parent * local, what every glTF viewer draws) and under --policy; it names the nodes that\n"
                "shear and why: the nearest ancestor with a non-uniform scale, and the node's own rotation.\n"
                "Without --at or --sample it reads the rest pose (the nodes' own TRS or matrices).",
                "Exit codes: 0, 1 (the file cannot be read or is not valid glTF), 2 (usage), 3 (--max-skew exceeded).");
  parser.addPositional("FILE", path, "the .gltf or .glb file", "one file at a time");
  parser.addValue("--policy", [&](const std::string& v) { o.policy = checkPolicy(v); },
                  "the policy to compare with (default trs): " + policyNamesJoined(", "), "P");
  const CLI::Option* at = parser.addValue("--at", [&](const std::string& v) { o.at = parseNumber(v, "--at"); },
                                          "the animation's pose at T seconds", "T");
  const CLI::Option* sample = parser.addInteger("--sample", o.samples, 2, 100000,
                                                "N evenly spaced times over the animation's keys: each node's largest skew and when");
  const CLI::Option* animation = parser.addText("--animation", o.animation, "which animation, by name (default: the file's first)", "NAME");
  parser.addFlag("--json", o.json, "machine-readable output: the node fields of `skewlab world --json`, per rule");
  parser.addValue("--max-skew", [&](const std::string& v) { o.maxSkew = parseNumber(v, "--max-skew"); },
                  "exit 3 when any node's skew under glTF's chain is above DEG degrees (a lint for pipelines;\n"
                  "with --sample, at any sampled time)",
                  "DEG");
  if (!parser.parse(std::move(args))) return kExitOk;
  if (!path) throw UsageError("say which file: skewlab inspect FILE.gltf|FILE.glb");
  o.path = *path;
  if (o.maxSkew && !(*o.maxSkew >= 0.0)) throw UsageError("--max-skew takes an angle of 0 degrees or more");
  atMostOne({at, sample});
  needs(animation, {at, sample});
  if (o.at && !std::isfinite(*o.at)) throw UsageError("--at takes a finite time in seconds");

  const io::GltfLoadResult loaded = io::loadGltfFile(o.path);
  if (!loaded.file) throw InputError(loaded.error);
  const io::GltfFile& f = *loaded.file;
  const io::GltfAnimation* chosen = nullptr;
  if (o.at || o.samples) {
    if (f.animations.empty()) throw InputError(o.path + ": the file has no animation (--at and --sample read one)");
    for (const io::GltfAnimation& a : f.animations)
      if (!o.animation || a.name == *o.animation) {
        chosen = &a;
        break;
      }
    if (chosen == nullptr) {
      std::string names;
      for (const io::GltfAnimation& a : f.animations) names += (names.empty() ? "\"" : ", \"") + a.name + "\"";
      throw InputError(o.path + ": no animation named \"" + *o.animation + "\" (the file has " + names + ")");
    }
    o.animation = chosen->name;
  }
  const double worst = o.samples ? reportSamples(f, *chosen, o)
                                 : reportPose(f, evaluatePose(f, chosen, o.at.value_or(0.0), o.policy), o,
                                              chosen ? " at t = " + fixed(*o.at, 3) + " s of animation \"" + chosen->name + "\"" : "");
  if (o.maxSkew && worst > *o.maxSkew) {
    std::cerr << "skewlab inspect: a node's skew (" << fixed(worst, 2) << " deg) is above --max-skew " << fixed(*o.maxSkew, 2) << "\n";
    return kExitSkewAboveLimit;
  }
  return kExitOk;
}

}  // namespace skewlab::cli
