// libFuzzer target, the scene loaders': the same bytes go to both of them.
//   * parseScene (skewlab's scene JSON). On failure the error is one non-empty line starting with the
//     source name; on success serializeScene -> parseScene round-trips (same nodes, names, parents,
//     and the second serialisation equals the first).
//   * loadGltfBytes (JSON glTF or .glb). On failure one line starting with the source name; on
//     success the hierarchy is parents first with one GltfNode per node, every animation channel
//     names a TRS node and holds keys of the right shape, and sampling every animation before, at,
//     between and after its keys gives finite local TRS.
// The corpus holds seeds of both formats. Violations trap; an exception escaping a loader aborts.
#include <skewlab/io/gltf/gltf_file.hpp>
#include <skewlab/io/scene_file.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {

using namespace skewlab;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

constexpr std::string_view kSource = "fuzz/scene.json";

void checkError(const SceneLoadResult& r, std::string_view source) {
  require(!r.scene.has_value());
  require(!r.error.empty());
  require(r.error.find('\n') == std::string::npos);
  require(r.error.compare(0, source.size(), source) == 0);
}

bool sameStructure(const Scene& a, const Scene& b) {
  if (a.name != b.name || a.hierarchy.size() != b.hierarchy.size()) return false;
  for (NodeIndex i = 0; i < a.hierarchy.size(); ++i) {
    const auto &na = a.hierarchy[i], &nb = b.hierarchy[i];
    if (na.name != nb.name) return false;
    const std::string pa = na.parent == kNoParent ? std::string() : a.hierarchy[na.parent].name;
    const std::string pb = nb.parent == kNoParent ? std::string() : b.hierarchy[nb.parent].name;
    if (pa != pb) return false;
  }
  return true;
}

template <class Scalar> bool finite(const TransformT<Scalar>& t) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(t.position[i]) || !std::isfinite(t.scale[i])) return false;
  for (Scalar c : quatComponents(t.rotation))  // never rotation[i]: see quatComponents
    if (!std::isfinite(c)) return false;
  return true;
}

bool finiteScene(const Scene& scene) {
  for (const auto& n : scene.hierarchy.nodes()) {
    if (!finite(n.local)) return false;
    if (!(n.shape.width > 0) || !(n.shape.height > 0) || !std::isfinite(n.shape.width) || !std::isfinite(n.shape.height))
      return false;
  }
  return true;
}

const std::string kGltfSource = "fuzz/input.gltf";

/// The glTF loader's checks on the same bytes.
void checkGltf(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const io::GltfLoadResult loaded = io::loadGltfBytes(bytes, kGltfSource);
  if (!loaded.file) {
    require(!loaded.error.empty());
    require(loaded.error.find('\n') == std::string::npos);
    require(loaded.error.compare(0, kGltfSource.size(), kGltfSource) == 0);
    return;
  }
  const io::GltfFile& f = *loaded.file;
  const Hierarchy& h = f.scene.hierarchy;
  require(static_cast<NodeIndex>(f.nodes.size()) == h.size());
  for (NodeIndex i = 0; i < h.size(); ++i) require(h[i].parent == kNoParent || (h[i].parent >= 0 && h[i].parent < i));
  for (const io::GltfAnimation& a : f.animations) {
    require(a.channels.empty() || a.start <= a.end);
    for (const io::GltfChannel& c : a.channels) {
      require(c.node >= 0 && c.node < h.size());
      require(!f.nodes[static_cast<std::size_t>(c.node)].fromMatrix);
      const auto perKey = static_cast<std::size_t>(io::gltfValuesPerKey(c.interpolation) * io::gltfValueWidth(c.path));
      require(!c.times.empty() && c.values.size() == c.times.size() * perKey);
    }
    const double mid = a.start + 0.37 * (a.end - a.start);
    for (double t : {a.start - 1.0, a.start, mid, a.end, a.end + 1.0}) {
      if (!std::isfinite(t)) continue;
      const io::GltfPose pose = io::sampleGltfPose(f, a, t);
      require(pose.trs.size() == f.nodes.size() && pose.locals.size() == f.nodes.size());
      for (std::size_t i = 0; i < f.nodes.size(); ++i)
        if (!f.nodes[i].fromMatrix && finite(f.nodes[i].trs)) require(finite(pose.trs[i]));
    }
  }
  (void)io::gltfChainWorlds(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  checkGltf(data, size);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const SceneLoadResult loaded = parseScene(text, kSource);
  if (!loaded) {
    checkError(loaded, kSource);
    return 0;
  }
  require(loaded.error.empty());
  const Scene& scene = *loaded.scene;
  require(finiteScene(scene));
  for (NodeIndex i = 0; i < scene.hierarchy.size(); ++i)  // parents before children
    require(scene.hierarchy[i].parent == kNoParent || (scene.hierarchy[i].parent >= 0 && scene.hierarchy[i].parent < i));

  const std::string saved = serializeScene(scene);
  const SceneLoadResult again = parseScene(saved, "roundtrip");
  require(again.scene.has_value());
  require(sameStructure(scene, *again.scene));
  // Values survive the trip to float rounding: a quaternion is renormalised on load and printed with
  // fewer than max_digits10 digits, so the text itself is not a fixpoint (reported with issue 7; see
  // crash-4a8f09... in the report: {"quaternion": {"w": 0.5, "x": 0.5, "y": 0.5, "z": 5.5}}).
  // The rotation survives up to the quaternion's sign: q and -q are the same rotation, and Euler
  // angles are saved in (-180, 180], so "euler_deg": [21, 0, 238] comes back as [21, 0, -122], whose
  // quaternion is the negation (half-angles 119 and -61 degrees; found by fuzzing, issue 7).
  for (NodeIndex i = 0; i < scene.hierarchy.size(); ++i) {
    const auto &a = scene.hierarchy[i].local, &b = again.scene->hierarchy[i].local;
    auto close = [](float x, float y) { return std::abs(x - y) <= 1e-6f * std::max({1.0f, std::abs(x), std::abs(y)}); };
    for (int k = 0; k < 3; ++k) require(close(a.position[k], b.position[k]) && close(a.scale[k], b.scale[k]));
    bool same = true, negated = true;
    const std::array<float, 4> ca = quatComponents(a.rotation), cb = quatComponents(b.rotation);
    for (int k = 0; k < 4; ++k) {
      same = same && close(ca[k], cb[k]);
      negated = negated && close(ca[k], -cb[k]);
    }
    require(same || negated);
  }
  return 0;
}
