// Scene JSON load/save. Parsing uses nlohmann::json; error positions for semantic errors are found
// by walking the (already valid) text to the offending value, so every message can say LINE:COL.
#include "scene_file.hpp"

#include "atomic_write.hpp"
#include "float_text.hpp"

#include "../policy.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <variant>

namespace skewlab {
namespace {

using Json = nlohmann::json;
using PathStep = std::variant<std::string, std::size_t>;
using JsonPath = std::vector<PathStep>;

constexpr std::string_view kFormat = "skewlab-scene";
constexpr int kVersion = 1;

// ---- Locating a JSON path in text --------------------------------------------------------------
// The text is known to be valid JSON (nlohmann parsed it), so the walker can be simple.
class JsonLocator {
 public:
  explicit JsonLocator(std::string_view text) : text_(text) {}

  // Byte offset of the value at `path` (or of its key, when wantKey and the last step is a key).
  std::optional<std::size_t> find(const JsonPath& path, bool wantKey) {
    pos_ = 0;
    return walk(path, 0, wantKey);
  }

 private:
  std::optional<std::size_t> walk(const JsonPath& path, std::size_t depth, bool wantKey) {
    skipSpace();
    if (depth == path.size()) return pos_;
    if (pos_ >= text_.size()) return std::nullopt;
    const char c = text_[pos_];
    if (c == '{' && std::holds_alternative<std::string>(path[depth])) {
      ++pos_;
      while (true) {
        skipSpace();
        if (pos_ >= text_.size() || text_[pos_] == '}') return std::nullopt;
        const std::size_t keyAt = pos_;
        const std::string key = readString();
        skipSpace();
        ++pos_;  // ':'
        if (key == std::get<std::string>(path[depth])) {
          if (wantKey && depth + 1 == path.size()) return keyAt;
          return walk(path, depth + 1, wantKey);
        }
        skipValue();
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
      }
    }
    if (c == '[' && std::holds_alternative<std::size_t>(path[depth])) {
      ++pos_;
      for (std::size_t i = 0;; ++i) {
        skipSpace();
        if (pos_ >= text_.size() || text_[pos_] == ']') return std::nullopt;
        if (i == std::get<std::size_t>(path[depth])) return walk(path, depth + 1, wantKey);
        skipValue();
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
      }
    }
    return std::nullopt;
  }

  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\r' || text_[pos_] == '\t'))
      ++pos_;
  }

  std::string readString() {
    std::string out;
    ++pos_;  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') ++pos_;
      if (pos_ < text_.size()) out += text_[pos_++];
    }
    ++pos_;  // closing quote
    return out;
  }

  void skipValue() {
    skipSpace();
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    if (c == '"') {
      readString();
      return;
    }
    if (c == '{' || c == '[') {
      int nesting = 0;
      while (pos_ < text_.size()) {
        const char d = text_[pos_];
        if (d == '"') {
          readString();
          continue;
        }
        if (d == '{' || d == '[') ++nesting;
        if (d == '}' || d == ']') {
          if (--nesting == 0) {
            ++pos_;
            return;
          }
        }
        ++pos_;
      }
      return;
    }
    while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' && text_[pos_] != ']') ++pos_;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::string lineColumn(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// ---- Validation --------------------------------------------------------------------------------
struct InvalidScene {
  JsonPath path;
  std::string message;
  bool atKey = false;
};

// A user string (key, node name) inside an error message, JSON-quoted so that control characters
// (an escaped newline in a key) cannot split the one-line message.
std::string jsonQuoted(const std::string& text) {
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

[[noreturn]] void invalid(JsonPath path, std::string message, bool atKey = false) {
  throw InvalidScene{std::move(path), std::move(message), atKey};
}

JsonPath child(JsonPath path, PathStep step) {
  path.push_back(std::move(step));
  return path;
}

std::string describe(const JsonPath& path) {
  std::string out;
  for (const auto& step : path) {
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!out.empty()) out += '.';
      out += *key;
    } else {
      out += '[' + std::to_string(std::get<std::size_t>(step)) + ']';
    }
  }
  return out;
}

void requireKeys(const Json& object, const JsonPath& path, std::initializer_list<std::string_view> allowed) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (auto a : allowed) known = known || it.key() == a;
    if (!known) invalid(child(path, it.key()), "unknown key " + jsonQuoted(it.key()), true);
  }
}

float finiteNumber(const Json& value, const JsonPath& path) {
  if (!value.is_number()) invalid(path, describe(path) + " must be a number");
  const double d = value.get<double>();
  if (!std::isfinite(d) || std::abs(d) > double(std::numeric_limits<float>::max()))
    invalid(path, describe(path) + " is not a finite float");
  return static_cast<float>(d);
}

Vec3<float> vec3(const Json& value, const JsonPath& path) {
  if (!value.is_array() || value.size() != 3) invalid(path, describe(path) + " must be an array of 3 numbers");
  return {finiteNumber(value[0], child(path, std::size_t{0})), finiteNumber(value[1], child(path, std::size_t{1})),
          finiteNumber(value[2], child(path, std::size_t{2}))};
}

// The rotation a file's "euler_deg" stands for, shared by the loader and the saver's shortest-text
// search. Evaluated in double and rounded once to float, so that the quaternion a file gives is the
// nearest float to the exact rotation of its (float) angles, whatever their size.
Quat<float> quatFromEulerDegrees(const Vec3<float>& deg) {
  const Vec3<double> e(radians(double(deg.x)), radians(double(deg.y)), radians(double(deg.z)));
  return Quat<float>(quatFromEulerXYZ(e));
}

struct ParsedRotation {
  Quat<float> q;
  RotationForm form;
};

ParsedRotation rotation(const Json& value, const JsonPath& path) {
  if (!value.is_object() || value.size() != 1)
    invalid(path, describe(path) + " must be {\"euler_deg\": [x, y, z]} or {\"quaternion\": {\"w\":..,\"x\":..,\"y\":..,\"z\":..}}");
  requireKeys(value, path, {"euler_deg", "quaternion"});
  if (value.contains("euler_deg")) {
    const Vec3<float> e = vec3(value["euler_deg"], child(path, "euler_deg"));
    return {quatFromEulerDegrees(e), RotationForm::euler};
  }
  const JsonPath qp = child(path, "quaternion");
  const Json& q = value["quaternion"];
  if (!q.is_object()) invalid(qp, describe(qp) + " must be an object {\"w\", \"x\", \"y\", \"z\"}");
  requireKeys(q, qp, {"w", "x", "y", "z"});
  for (const char* k : {"w", "x", "y", "z"})
    if (!q.contains(k)) invalid(qp, describe(qp) + " is missing \"" + k + "\"");
  Quat<float> out(finiteNumber(q["w"], child(qp, "w")), finiteNumber(q["x"], child(qp, "x")),
                  finiteNumber(q["y"], child(qp, "y")), finiteNumber(q["z"], child(qp, "z")));
  // Normalised in double: the float length of a component near 1e37 overflows to inf (and q / inf = 0).
  const Quat<double> wide(out);
  const double norm = glm::length(wide);
  if (!(norm > 1e-6)) invalid(qp, describe(qp) + " has zero length and is not a rotation");
  return {Quat<float>(wide / norm), RotationForm::quaternion};
}

struct RawNode {
  NodeT<float> node;
  std::string parentName;
  JsonPath path;
};

Scene buildScene(const Json& root) {
  if (!root.is_object()) invalid({}, "the top level must be a JSON object");
  requireKeys(root, {}, {"format", "version", "name", "policy", "nodes"});
  if (!root.contains("format") || root["format"] != kFormat)
    invalid({"format"}, "\"format\" must be \"skewlab-scene\"");
  if (!root.contains("version") || !root["version"].is_number_integer())
    invalid({"version"}, "\"version\" must be an integer (this build reads version 1)");
  if (root["version"].get<long long>() != kVersion)
    invalid({"version"}, "unsupported version " + root["version"].dump() + " (this build reads version 1)");
  Scene scene;
  if (root.contains("name")) {
    if (!root["name"].is_string()) invalid({"name"}, "\"name\" must be a string");
    scene.name = root["name"].get<std::string>();
  }
  if (root.contains("policy")) {
    if (!root["policy"].is_string() || !findPolicyInfo(root["policy"].get<std::string>()))
      invalid({"policy"}, "\"policy\" must be a policy name (see skewlab policies), got " + root["policy"].dump());
    scene.policy = root["policy"].get<std::string>();
  }
  if (!root.contains("nodes") || !root["nodes"].is_array() || root["nodes"].empty())
    invalid({"nodes"}, "\"nodes\" must be a non-empty array");

  std::vector<RawNode> raw;
  std::map<std::string, std::size_t> byName;
  const Json& nodes = root["nodes"];
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const JsonPath np{std::string("nodes"), i};
    const Json& n = nodes[i];
    if (!n.is_object()) invalid(np, describe(np) + " must be an object");
    requireKeys(n, np, {"name", "parent", "position", "rotation", "scale", "shape", "inherit"});
    RawNode r;
    r.path = np;
    if (!n.contains("name") || !n["name"].is_string() || n["name"].get<std::string>().empty())
      invalid(n.contains("name") ? child(np, "name") : np, describe(np) + " needs a non-empty string \"name\"");
    r.node.name = n["name"].get<std::string>();
    if (byName.count(r.node.name)) invalid(child(np, "name"), "duplicate node name " + jsonQuoted(r.node.name));
    if (n.contains("parent") && !n["parent"].is_null()) {
      if (!n["parent"].is_string()) invalid(child(np, "parent"), "\"parent\" must be a node name or null");
      r.parentName = n["parent"].get<std::string>();
    }
    if (n.contains("position")) r.node.local.position = vec3(n["position"], child(np, "position"));
    if (n.contains("rotation")) {
      const ParsedRotation rot = rotation(n["rotation"], child(np, "rotation"));
      r.node.local.rotation = rot.q;
      r.node.rotationForm = rot.form;
    }
    if (n.contains("scale")) r.node.local.scale = vec3(n["scale"], child(np, "scale"));
    if (n.contains("shape")) {
      const JsonPath sp = child(np, "shape");
      const Json& s = n["shape"];
      if (!s.is_object()) invalid(sp, describe(sp) + " must be {\"width\": w, \"height\": h}");
      requireKeys(s, sp, {"width", "height"});
      for (const char* k : {"width", "height"}) {
        if (!s.contains(k)) invalid(sp, describe(sp) + " is missing \"" + k + "\"");
        const float v = finiteNumber(s[k], child(sp, k));
        if (!(v > 0.0f)) invalid(child(sp, k), "shape " + std::string(k) + " must be > 0 (got " + s[k].dump() + ")");
      }
      r.node.shape = Shape{s["width"].get<float>(), s["height"].get<float>()};
    }
    if (n.contains("inherit")) {
      const JsonPath ip = child(np, "inherit");
      if (!n["inherit"].is_string() || !findPolicyInfo(n["inherit"].get<std::string>()))
        invalid(ip, "node " + jsonQuoted(r.node.name) + ": \"inherit\" must be a policy name, got " + n["inherit"].dump());
      r.node.inherit = n["inherit"].get<std::string>();
      if (scene.policy.empty())
        invalid(ip, "node " + jsonQuoted(r.node.name) + ": \"inherit\" needs the scene's \"policy\" (the policy it overrides)");
      const std::string refused = nodeInheritError(scene.policy, r.node.inherit);
      if (!refused.empty()) invalid(ip, "node " + jsonQuoted(r.node.name) + ": " + refused);
    }
    byName[r.node.name] = raw.size();
    raw.push_back(std::move(r));
  }

  // Parents before children: resolve names, then add in core's parentsFirstOrder (the file's order,
  // each node after its ancestors).
  for (const RawNode& r : raw)
    if (!r.parentName.empty() && !byName.count(r.parentName))
      invalid(child(r.path, "parent"), "node " + jsonQuoted(r.node.name) + " has unknown parent " + jsonQuoted(r.parentName));
  std::vector<NodeIndex> parents(raw.size(), kNoParent);
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!raw[i].parentName.empty()) parents[i] = static_cast<NodeIndex>(byName.at(raw[i].parentName));
  const ParentsFirstOrder order = parentsFirstOrder(parents);
  if (!order.ok()) {
    const RawNode& r = raw[static_cast<std::size_t>(order.cycleAt)];
    invalid(child(r.path, "parent"), "parent cycle through node " + jsonQuoted(r.node.name));
  }
  std::vector<NodeIndex> newIndex(raw.size(), kNoParent);
  scene.hierarchy.reserve(static_cast<NodeIndex>(raw.size()));
  for (NodeIndex i : order.order) {
    NodeT<float> node = std::move(raw[static_cast<std::size_t>(i)].node);
    const NodeIndex p = parents[static_cast<std::size_t>(i)];
    node.parent = p == kNoParent ? kNoParent : newIndex[static_cast<std::size_t>(p)];
    newIndex[static_cast<std::size_t>(i)] = scene.hierarchy.add(std::move(node));
  }
  return scene;
}

}  // namespace

SceneLoadResult parseScene(std::string_view text, std::string_view sourceName) {
  const std::string source(sourceName);
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    if (colon != std::string::npos) what = what.substr(colon);
    return {std::nullopt, source + ":" + lineColumn(text, offset) + ": invalid JSON: " + what};
  } catch (const Json::out_of_range& e) {
    // nlohmann reports a number too large for a double ("number overflow parsing '1e999'") without a
    // position; the quoted token is in the message, so find it in the text.
    std::string what = e.what();
    const auto at = what.find("number overflow");
    what = at == std::string::npos ? what : what.substr(at);
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    std::string where;
    if (q1 != std::string::npos && q2 > q1) {
      const auto token = text.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (token != std::string_view::npos) where = ":" + lineColumn(text, token);
    }
    return {std::nullopt, source + where + ": invalid JSON: " + what + " (not a finite number)"};
  }
  try {
    return {buildScene(root), {}};
  } catch (const InvalidScene& e) {
    JsonLocator locator(text);
    const auto at = locator.find(e.path, e.atKey);
    return {std::nullopt, source + (at ? ":" + lineColumn(text, *at) : std::string()) + ": " + e.message};
  } catch (const Json::exception& e) {
    return {std::nullopt, source + ": invalid scene: " + e.what()};
  }
}

SceneLoadResult loadSceneFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path.string() + ": cannot open scene file: " + std::strerror(errno)};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return {std::nullopt, path.string() + ": read error"};
  return parseScene(buffer.str(), path.string());
}

// The shortest decimal that reads back as the same float, as a JSON number: files say 0.1, not
// 0.10000000149011612.
Json floatNumber(float f) { return Json(shortestDecimal(f)); }

Json floatArray(const Vec3<float>& v) { return Json::array({floatNumber(v.x), floatNumber(v.y), floatNumber(v.z)}); }

// The "euler_deg" to save for a node whose rotation is held as the float quaternion q: q's Euler
// angles, written with the fewest decimals that give q back.
//  * The angles are extracted in double: near gimbal lock x and z are ill-conditioned (only x +- z is
//    well determined), and an extraction in float is not accurate enough to give q back.
//  * The exact angles of a float quaternion are noisy decimals (38 -> 37.9999996), so the text is the
//    shortest rounding, 0 to 6 decimals for all three, whose reload (quatFromEulerDegrees) is within
//    4 float eps of q (up to sign); failing that, the float nearest each exact angle. 4 eps: that
//    fallback itself is within ~2 eps (each angle's float rounding, <= 5.4e-6 deg, moves q by
//    <= 0.4 eps, and q is rounded once), so a shorter text is taken only when it is as faithful up
//    to 2 eps.
//  * -0 is written as 0.
Vec3<float> savedEulerDegrees(const Quat<float>& q) {
  const Vec3<double> exact = eulerXYZFromQuat(Quat<double>(q));
  const Vec3<double> deg(degrees(exact.x), degrees(exact.y), degrees(exact.z));
  const std::array<float, 4> want = quatComponents(q);
  auto distance = [&](const Vec3<float>& candidate) {
    const std::array<float, 4> back = quatComponents(quatFromEulerDegrees(candidate));
    float same = 0, negated = 0;
    for (int i = 0; i < 4; ++i) {
      same = std::max(same, std::abs(back[i] - want[i]));
      negated = std::max(negated, std::abs(back[i] + want[i]));
    }
    return std::min(same, negated);
  };
  auto noNegativeZero = [](Vec3<float> v) {
    for (int i = 0; i < 3; ++i) v[i] = v[i] == 0.0f ? 0.0f : v[i];
    return v;
  };
  const float tolerance = 4 * std::numeric_limits<float>::epsilon();
  double scale = 1;
  for (int decimals = 0; decimals <= 6; ++decimals, scale *= 10) {
    const Vec3<float> candidate(float(std::round(deg.x * scale) / scale), float(std::round(deg.y * scale) / scale),
                                float(std::round(deg.z * scale) / scale));
    if (distance(candidate) <= tolerance) return noNegativeZero(candidate);
  }
  return noNegativeZero(Vec3<float>(deg));
}

std::string serializeScene(const Scene& scene) {
  Json nodes = Json::array();
  const Hierarchy& h = scene.hierarchy;
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& n = h[i];
    Json j;
    j["name"] = n.name;
    j["parent"] = n.parent == kNoParent ? Json(nullptr) : Json(h[n.parent].name);
    j["position"] = floatArray(n.local.position);
    if (n.rotationForm == RotationForm::euler) {
      j["rotation"] = {{"euler_deg", floatArray(savedEulerDegrees(n.local.rotation))}};
    } else {
      const Quat<float>& q = n.local.rotation;
      j["rotation"] = {{"quaternion", {{"w", floatNumber(q.w)}, {"x", floatNumber(q.x)}, {"y", floatNumber(q.y)}, {"z", floatNumber(q.z)}}}};
    }
    j["scale"] = floatArray(n.local.scale);
    j["shape"] = {{"width", floatNumber(n.shape.width)}, {"height", floatNumber(n.shape.height)}};
    if (!n.inherit.empty()) j["inherit"] = n.inherit;
    nodes.push_back(std::move(j));
  }
  Json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["name"] = scene.name;
  if (!scene.policy.empty()) root["policy"] = scene.policy;
  root["nodes"] = std::move(nodes);
  return root.dump(2) + "\n";
}

SceneSaveResult saveSceneFile(const Scene& scene, const std::filesystem::path& path) {
  return {writeFileAtomically(path, serializeScene(scene)).error};
}

}  // namespace skewlab
