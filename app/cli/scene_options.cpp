#include "cli/scene_options.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"

#include <skewlab/io/scene_file.hpp>
#include <skewlab/policy.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

namespace skewlab::cli {

std::string policyNamesJoined(std::string_view separator) {
  std::string out;
  for (const auto& p : policyCatalog()) {
    if (!out.empty()) out += separator;
    out += p.name;
  }
  return out;
}

std::string checkPolicy(std::string_view name) {
  for (const auto& p : policyCatalog())
    if (p.name == name) return std::string(name);
  throw UsageError("unknown mode \"" + std::string(name) + "\" (expected " + policyNamesJoined("|") + ")");
}

std::string effectiveMode(const std::optional<std::string>& mode, const Scene& scene) {
  if (mode) return *mode;
  return scene.policy.empty() ? std::string("chain") : scene.policy;
}

std::unique_ptr<InheritancePolicy<float>> makeScenePolicy(const Scene& scene, std::string_view mode) {
  auto policy = makePolicy<float>(mode);
  if (!policy) throw UsageError("unknown mode \"" + std::string(mode) + "\"");
  for (const auto& n : scene.hierarchy.nodes()) {
    const std::string refused = nodeInheritError(mode, n.inherit);
    if (!refused.empty()) throw UsageError("node " + n.name + ": " + refused);
  }
  applyNodeInherit(*policy, scene.hierarchy);
  return policy;
}

Scene resolveScene(std::string_view spec) {
  if (auto preset = makePreset(spec)) return *preset;
  const std::filesystem::path path{std::string(spec)};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::string presets;
    for (auto n : presetNames()) presets += (presets.empty() ? "" : "|") + std::string(n);
    throw UsageError("unknown scene \"" + std::string(spec) + "\": not a preset (" + presets + ") nor an existing file");
  }
  SceneLoadResult loaded = loadSceneFile(path);
  if (!loaded) throw InputError(loaded.error);
  if (loaded.scene->name.empty()) loaded.scene->name = path.stem().string();
  return std::move(*loaded.scene);
}

std::string ParameterRef::text() const { return node + "." + field + (component.empty() ? "" : "." + component); }

ParameterRef parseParameter(std::string_view text, const Scene& scene) {
  const auto parts = split(text, '.');
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError("\"" + std::string(text) + "\": expected NODE.FIELD or NODE.FIELD.COMPONENT");
  ParameterRef ref{std::string(parts[0]), std::string(parts[1]), parts.size() == 3 ? std::string(parts[2]) : ""};
  if (!scene.hierarchy.find(ref.node)) {
    std::string names;
    for (const auto& n : scene.hierarchy.nodes()) names += (names.empty() ? "" : ", ") + n.name;
    throw UsageError("unknown node \"" + ref.node + "\" in \"" + std::string(text) + "\" (scene has " + names + ")");
  }
  const bool isShape = ref.field == "shape";
  if (ref.field != "position" && ref.field != "rotation" && ref.field != "scale" && !isShape && ref.field != "inherit")
    throw UsageError("unknown field \"" + ref.field + "\" in \"" + std::string(text) +
                     "\" (expected position, rotation, scale, shape or inherit)");
  if (ref.field == "inherit" && !ref.component.empty())
    throw UsageError("\"" + std::string(text) + "\": inherit has no component (e.g. B.inherit=fbx-rrs)");
  if (!ref.component.empty()) {
    const bool ok = isShape ? (ref.component == "width" || ref.component == "height")
                            : (ref.component == "x" || ref.component == "y" || ref.component == "z");
    if (!ok)
      throw UsageError("unknown component \"" + ref.component + "\" in \"" + std::string(text) + "\" (expected " +
                       (isShape ? "width or height" : "x, y or z") + ")");
  }
  return ref;
}

void setParameter(Scene& scene, const ParameterRef& ref, const std::vector<double>& values) {
  if (ref.field == "inherit") throw UsageError(ref.text() + " takes a policy name, not numbers");
  auto& node = scene.hierarchy[*scene.hierarchy.find(ref.node)];
  const std::size_t fieldSize = ref.field == "shape" ? 2 : 3;
  const bool uniformAllowed = ref.field == "scale" || ref.field == "shape";
  const std::size_t expected = ref.component.empty() ? fieldSize : 1;
  if (values.size() != expected && !(ref.component.empty() && uniformAllowed && values.size() == 1))
    throw UsageError(ref.text() + " takes " + std::to_string(expected) + " value" + (expected == 1 ? "" : "s") +
                     ", got " + std::to_string(values.size()));
  auto componentIndex = [&](const std::string& c) { return c == "x" || c == "width" ? 0 : c == "y" || c == "height" ? 1 : 2; };
  auto assign = [&](auto& target) {  // target: a float array of fieldSize components
    if (!ref.component.empty()) {
      target[componentIndex(ref.component)] = static_cast<float>(values[0]);
    } else {
      for (std::size_t i = 0; i < fieldSize; ++i) target[i] = static_cast<float>(values.size() == 1 ? values[0] : values[i]);
    }
  };
  for (double v : values)
    if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<float>::max()))
      throw UsageError(ref.text() + ": " + std::to_string(v) + " does not fit a float");
  if (ref.field == "position") {
    float p[3] = {node.local.position.x, node.local.position.y, node.local.position.z};
    assign(p);
    node.local.position = {p[0], p[1], p[2]};
  } else if (ref.field == "scale") {
    float s[3] = {node.local.scale.x, node.local.scale.y, node.local.scale.z};
    assign(s);
    node.local.scale = {s[0], s[1], s[2]};
  } else if (ref.field == "rotation") {
    const Vec3<float> e = eulerXYZFromQuat(node.local.rotation);
    float d[3] = {degrees(e.x), degrees(e.y), degrees(e.z)};
    assign(d);
    node.local.rotation = quatFromEulerXYZ(Vec3<float>(radians(d[0]), radians(d[1]), radians(d[2])));
    node.rotationForm = RotationForm::euler;
  } else {
    float s[2] = {node.shape.width, node.shape.height};
    assign(s);
    if (!(s[0] > 0.0f) || !(s[1] > 0.0f)) throw UsageError(ref.text() + ": a shape size must be > 0");
    node.shape = {s[0], s[1]};
  }
}

void applySet(Scene& scene, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw UsageError("--set \"" + std::string(assignment) + "\": expected NODE.FIELD=VALUE");
  const ParameterRef ref = parseParameter(assignment.substr(0, eq), scene);
  if (ref.field == "inherit") {
    // A policy name, or empty for the scene's policy; its family is checked against the mode by makeScenePolicy.
    const std::string name(trim(assignment.substr(eq + 1)));
    if (!name.empty() && !findPolicyInfo(name))
      throw UsageError("--set " + ref.text() + ": unknown policy \"" + name + "\" (expected " + policyNamesJoined("|") + ")");
    scene.hierarchy[*scene.hierarchy.find(ref.node)].inherit = name;
    return;
  }
  setParameter(scene, ref, parseNumberList(assignment.substr(eq + 1), "--set " + ref.text()));
}

void addSceneOptions(Parser& parser, SceneArguments& into, unsigned flags, std::string_view sceneDefault) {
  if (flags & kSceneFlag) {
    std::string presets;
    for (auto n : presetNames()) presets += (presets.empty() ? "" : ", ") + std::string(n);
    parser.addText("--scene", into.scene,
                   "a preset (" + presets + ")\nor a scene JSON file" +
                       (sceneDefault.empty() ? std::string() : "; " + std::string(sceneDefault)),
                   "S");
  }
  if (flags & kModeFlag) {
    std::string modes = "inheritance policy (default: the scene file's \"policy\", else chain):";
    for (const auto& p : policyCatalog()) modes += "\n  " + std::string(p.name) + ": " + std::string(p.summary);
    parser.addValue("--mode", [&into](const std::string& v) { into.mode = checkPolicy(v); }, modes, "M");
  }
  if (flags & kSetFlag)
    parser.addRepeated("--set", into.sets,
                       "override a parameter; repeatable. P is NODE.FIELD or NODE.FIELD.COMPONENT with FIELD\n"
                       "position | rotation (Euler XYZ, degrees) | scale | shape (width,height) |\n"
                       "inherit (a policy of the mode's family for that node, empty for the mode's own).\n"
                       "e.g. --set B.rotation.z=50   --set A.scale=2,1,1   --set A.scale=3" +
                           std::string((flags & kModeFlag) ? "\n     --mode fbx-rsrs --set B.inherit=fbx-rrs" : ""),
                       "P=V");
  if (flags & kSweepFlag)
    parser.addText("--sweep", into.sweep,
                   "STEPS values of one component P (NODE.FIELD.COMPONENT) from FROM to TO inclusive,\n"
                   "in order, with one policy object (temporal policies carry state step to step)",
                   "P=FROM:TO:STEPS");
}

Scene sceneFromArguments(const SceneArguments& arguments, std::string_view fallback) {
  Scene scene = resolveScene(arguments.scene ? std::string_view(*arguments.scene) : fallback);
  for (const auto& s : arguments.sets) applySet(scene, s);
  return scene;
}

SweepSpec parseSweep(std::string_view text, const Scene& scene) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos)
    throw UsageError("--sweep \"" + std::string(text) + "\": expected NODE.FIELD.COMPONENT=FROM:TO:STEPS");
  SweepSpec sweep;
  sweep.parameter = parseParameter(text.substr(0, eq), scene);
  if (sweep.parameter.field == "inherit")
    throw UsageError("--sweep " + sweep.parameter.text() + ": inherit is a policy name, not a number to sweep");
  if (sweep.parameter.component.empty())
    throw UsageError("--sweep " + sweep.parameter.text() + ": name one component, e.g. " + sweep.parameter.text() +
                     (sweep.parameter.field == "shape" ? ".width" : ".z"));
  const auto range = split(text.substr(eq + 1), ':');
  if (range.size() != 3) throw UsageError("--sweep \"" + std::string(text) + "\": expected FROM:TO:STEPS");
  sweep.from = parseNumber(range[0], "--sweep FROM");
  sweep.to = parseNumber(range[1], "--sweep TO");
  // Every step's value must be a float; checking the ends also keeps TO - FROM finite.
  for (double v : {sweep.from, sweep.to})
    if (std::abs(v) > double(std::numeric_limits<float>::max()))
      throw UsageError("--sweep " + sweep.parameter.text() + ": " + std::to_string(v) + " does not fit a float");
  sweep.steps = static_cast<int>(parseInteger(range[2], "--sweep STEPS", 1, 100000));
  return sweep;
}

}  // namespace skewlab::cli
