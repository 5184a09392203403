// gltf_file: tinygltf's model to a skewlab hierarchy (see gltf_file.hpp).
#include <skewlab/io/gltf/gltf_file.hpp>

#include <skewlab/transform.hpp>

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>

namespace skewlab::io {
namespace {

std::string firstLine(std::string text) {
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const std::size_t nl = text.find('\n');
  return nl == std::string::npos ? text : text.substr(0, nl);
}

bool isBinary(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::string_view(magic, 4) == "glTF";
}

// Images are not needed: accept them undecoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::string nodeLabel(const tinygltf::Model& m, int i) {
  const std::string& name = m.nodes[static_cast<std::size_t>(i)].name;
  return "node " + std::to_string(i) + (name.empty() ? "" : " (\"" + name + "\")");
}

/// The node's local matrix, or an error.
std::string localMatrix(const tinygltf::Model& m, int i, GltfNode& out) {
  const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(i)];
  const std::string label = nodeLabel(m, i);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) return label + ": \"matrix\" has " + std::to_string(n.matrix.size()) + " numbers, not 16";
    if (!allFinite(n.matrix)) return label + ": \"matrix\" is not finite";
    out.fromMatrix = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out.local[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];  // column-major, as glTF
    return {};
  }
  if (!n.translation.empty() && n.translation.size() != 3) return label + ": \"translation\" needs 3 numbers";
  if (!n.rotation.empty() && n.rotation.size() != 4) return label + ": \"rotation\" needs 4 numbers";
  if (!n.scale.empty() && n.scale.size() != 3) return label + ": \"scale\" needs 3 numbers";
  if (!allFinite(n.translation) || !allFinite(n.rotation) || !allFinite(n.scale)) return label + ": a TRS number is not finite";
  TransformT<double> t;
  if (!n.translation.empty()) t.position = Vec3<double>(n.translation[0], n.translation[1], n.translation[2]);
  if (!n.rotation.empty()) t.rotation = Quat<double>(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x y z w
  if (!n.scale.empty()) t.scale = Vec3<double>(n.scale[0], n.scale[1], n.scale[2]);
  out.trs = t;
  out.local = toMatrix(t);
  return {};
}

/// The hierarchy's TRS for a node (after localMatrix): the file's TRS, or the matrix's shear-free
/// T R diag(f k).
TransformT<float> hierarchyTransform(GltfNode& node) {
  if (!node.fromMatrix) return node.trs.cast<float>();
  TransformT<double> t;
  const AffineDecomposition<double> d = affineDecompose(node.local);
  node.status = d.status;
  if (d.status == DecomposeStatus::not_finite) return t.cast<float>();
  t.position = d.t;
  t.rotation = glm::quat_cast(d.R);
  t.scale = d.f * d.k;
  const Mat4<double> rebuilt = recomposeShearFree(d);
  double diff = 0.0, norm = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      diff += (node.local[c][r] - rebuilt[c][r]) * (node.local[c][r] - rebuilt[c][r]);
      norm += node.local[c][r] * node.local[c][r];
    }
  node.shearDropped = norm > 0.0 ? std::sqrt(diff / norm) : 0.0;
  return t.cast<float>();
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

/// Accessor `a` as floats of glTF type `type` (SCALAR, VEC3 or VEC4) appended to `out`, or an error.
std::string readFloats(const tinygltf::Model& m, int a, int type, std::vector<double>& out) {
  const int width = type == TINYGLTF_TYPE_SCALAR ? 1 : type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
  if (a < 0 || a >= static_cast<int>(m.accessors.size()))
    return "accessor " + std::to_string(a) + " does not exist (the file has " + std::to_string(m.accessors.size()) + ")";
  const tinygltf::Accessor& acc = m.accessors[static_cast<std::size_t>(a)];
  const std::string label = "accessor " + std::to_string(a);
  if (acc.sparse.isSparse) return label + " is sparse, which skewlab does not read yet";
  if (acc.type != type) return label + " is " + typeName(acc.type) + ", not " + typeName(type);
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    return label + " is not float (integer and normalised animation data is not read yet)";
  if (acc.count < 1) return label + " has no elements";
  if (acc.bufferView < 0 || acc.bufferView >= static_cast<int>(m.bufferViews.size()))
    return label + " has no buffer view (" + std::to_string(acc.bufferView) + ")";
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size()))
    return label + ": its buffer view names buffer " + std::to_string(view.buffer) + ", which does not exist";
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t element = static_cast<std::size_t>(width) * sizeof(float);
  const std::size_t stride = view.byteStride == 0 ? element : view.byteStride;
  if (stride < element) return label + ": its buffer view's byteStride " + std::to_string(stride) + " is smaller than an element";
  // Every bound below is checked before it is used in a sum, so no size_t arithmetic wraps.
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return label + ": its buffer view runs past its buffer (" + std::to_string(data.size()) + " bytes)";
  if (acc.byteOffset > view.byteLength || element > view.byteLength - acc.byteOffset ||
      acc.count - 1 > (view.byteLength - acc.byteOffset - element) / stride)
    return label + " runs past its buffer view (" + std::to_string(acc.count) + " elements)";
  const std::size_t begin = view.byteOffset + acc.byteOffset;
  const std::size_t first = out.size();
  out.resize(first + acc.count * static_cast<std::size_t>(width));
  for (std::size_t k = 0; k < acc.count; ++k)
    for (int c = 0; c < width; ++c) {
      float v = 0.0f;
      std::memcpy(&v, data.data() + begin + k * stride + static_cast<std::size_t>(c) * sizeof(float), sizeof v);
      if (!std::isfinite(v)) return label + " holds a NaN or an infinity (element " + std::to_string(k) + ")";
      out[first + k * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] = v;
    }
  return {};
}

/// The file's animations (TRS channels), or an error. `indexOf` maps a glTF node to the hierarchy.
std::string readAnimations(const tinygltf::Model& m, const std::vector<NodeIndex>& indexOf, const std::vector<GltfNode>& nodes,
                           GltfFile& file) {
  for (std::size_t ai = 0; ai < m.animations.size(); ++ai) {
    const tinygltf::Animation& src = m.animations[ai];
    GltfAnimation anim;
    anim.name = src.name.empty() ? "animation " + std::to_string(ai) : src.name;
    const std::string where = "animation " + std::to_string(ai) + (src.name.empty() ? "" : " (\"" + src.name + "\")");
    int skipped = 0;
    for (std::size_t ci = 0; ci < src.channels.size(); ++ci) {
      const tinygltf::AnimationChannel& ch = src.channels[ci];
      const std::string label = where + ", channel " + std::to_string(ci);
      GltfChannel out;
      if (ch.target_path == "weights" || ch.target_node < 0) {
        ++skipped;  // morph weights, or a target given by an extension
        continue;
      }
      if (ch.target_path == "translation") out.path = GltfPath::translation;
      else if (ch.target_path == "rotation") out.path = GltfPath::rotation;
      else if (ch.target_path == "scale") out.path = GltfPath::scale;
      else return label + ": unknown target path \"" + ch.target_path + "\"";
      if (ch.target_node >= static_cast<int>(indexOf.size()))
        return label + " targets node " + std::to_string(ch.target_node) + ", but the file has " + std::to_string(indexOf.size()) + " nodes";
      out.node = indexOf[static_cast<std::size_t>(ch.target_node)];
      if (nodes[static_cast<std::size_t>(out.node)].fromMatrix)
        return label + " animates " + nodeLabel(m, ch.target_node) + ", which gives a matrix (glTF allows TRS only on animated nodes)";
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(src.samplers.size()))
        return label + " names sampler " + std::to_string(ch.sampler) + ", which does not exist";
      const tinygltf::AnimationSampler& sampler = src.samplers[static_cast<std::size_t>(ch.sampler)];
      if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR") out.interpolation = GltfInterpolation::linear;
      else if (sampler.interpolation == "STEP") out.interpolation = GltfInterpolation::step;
      else if (sampler.interpolation == "CUBICSPLINE") out.interpolation = GltfInterpolation::cubicspline;
      else return label + ": unknown interpolation \"" + sampler.interpolation + "\"";
      if (std::string e = readFloats(m, sampler.input, TINYGLTF_TYPE_SCALAR, out.times); !e.empty()) return label + " times: " + e;
      for (std::size_t k = 1; k < out.times.size(); ++k)
        if (!(out.times[k] > out.times[k - 1])) return label + ": key times do not increase (key " + std::to_string(k) + ")";
      const int width = gltfValueWidth(out.path);
      if (std::string e = readFloats(m, sampler.output, width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, out.values); !e.empty())
        return label + " values: " + e;
      const auto perKey = static_cast<std::size_t>(gltfValuesPerKey(out.interpolation));
      if (out.values.size() != out.times.size() * perKey * static_cast<std::size_t>(width))
        return label + ": " + std::to_string(out.values.size() / static_cast<std::size_t>(width)) + " values for " +
               std::to_string(out.times.size()) + " key times" + (perKey == 3 ? " (a cubic spline needs 3 per key)" : "");
      anim.start = anim.channels.empty() ? out.times.front() : std::min(anim.start, out.times.front());
      anim.end = anim.channels.empty() ? out.times.back() : std::max(anim.end, out.times.back());
      anim.channels.push_back(std::move(out));
    }
    if (skipped > 0)
      file.warnings.push_back(where + ": " + std::to_string(skipped) + " channel(s) of morph weights or extension targets not read");
    file.animations.push_back(std::move(anim));
  }
  return {};
}

/// Key k's value (cubic spline: its middle element), gltfValueWidth numbers.
const double* keyValue(const GltfChannel& c, std::size_t k) {
  const auto perKey = static_cast<std::size_t>(gltfValuesPerKey(c.interpolation));
  return c.values.data() + (k * perKey + (perKey == 3 ? 1 : 0)) * static_cast<std::size_t>(gltfValueWidth(c.path));
}

/// The channel's value at t, gltfValueWidth numbers into out.
void sampleChannel(const GltfChannel& c, double t, double* out) {
  const int width = gltfValueWidth(c.path);
  const std::size_t n = c.times.size();
  const auto copy = [&](const double* v) { std::copy(v, v + width, out); };
  if (t <= c.times.front() || n == 1) return copy(keyValue(c, 0));
  if (t >= c.times.back()) return copy(keyValue(c, n - 1));
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
  const double d = c.times[k + 1] - c.times[k];
  const double s = (t - c.times[k]) / d;
  const double* a = keyValue(c, k);
  const double* b = keyValue(c, k + 1);
  switch (c.interpolation) {
    case GltfInterpolation::step: return copy(a);
    case GltfInterpolation::linear:
      if (c.path == GltfPath::rotation) {
        const Quat<double> q = glm::slerp(glm::normalize(Quat<double>(a[3], a[0], a[1], a[2])), glm::normalize(Quat<double>(b[3], b[0], b[1], b[2])), s);
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        return;
      }
      for (int i = 0; i < width; ++i) out[i] = a[i] + s * (b[i] - a[i]);
      return;
    case GltfInterpolation::cubicspline: {
      const double* outTangent = a + width;  // b_k: key k's third element
      const double* inTangent = b - width;   // a_k+1: key k+1's first element
      const double s2 = s * s, s3 = s2 * s;
      for (int i = 0; i < width; ++i)
        out[i] = (2 * s3 - 3 * s2 + 1) * a[i] + (s3 - 2 * s2 + s) * d * outTangent[i] + (-2 * s3 + 3 * s2) * b[i] + (s3 - s2) * d * inTangent[i];
      return;
    }
  }
}

}  // namespace

namespace {

/// The hierarchy and animations of a parsed model (the part of loading after tinygltf's).
GltfLoadResult buildFile(const tinygltf::Model& model, const std::string& where, const std::string& sceneName, const std::string& warn);

// Memory loads read no other file: an external buffer or image URI is refused, not looked up.
bool noFile(const std::string&, void*) { return false; }
std::string samePath(const std::string& path, void*) { return path; }
bool noRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err != nullptr) *err += "external file \"" + path + "\" is not read when loading from memory\n";
  return false;
}
bool noWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

}  // namespace

namespace {

/// tinygltf's parse through `load(loader, model, err, warn)`, then buildFile; errors name `where`.
/// `memory`: no file is read besides the bytes given (the filesystem callbacks refuse every path).
template <class Load> GltfLoadResult parseAndBuild(Load load, const std::string& where, const std::string& sceneName, bool memory) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  if (memory) loader.SetFsCallbacks({noFile, samePath, noRead, noWrite, nullptr});
  std::string err, warn;
  bool ok = false;
  try {
    ok = load(loader, model, err, warn);
  } catch (const std::exception& e) {  // its JSON parser's exceptions
    err = e.what();
  }
  if (!ok) {
    GltfLoadResult result;
    result.error = where + ": not a readable glTF file: " + (err.empty() ? std::string("tinygltf refused it") : firstLine(err));
    return result;
  }
  return buildFile(model, where, sceneName, warn);
}

}  // namespace

GltfLoadResult loadGltfFile(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    GltfLoadResult result;
    result.error = where + ": no such file";
    return result;
  }
  const bool binary = isBinary(path);
  return parseAndBuild(
      [&](tinygltf::TinyGLTF& loader, tinygltf::Model& model, std::string& err, std::string& warn) {
        return binary ? loader.LoadBinaryFromFile(&model, &err, &warn, where) : loader.LoadASCIIFromFile(&model, &err, &warn, where);
      },
      where, path.stem().string(), false);
}

GltfLoadResult loadGltfBytes(std::string_view bytes, const std::string& source) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    GltfLoadResult result;
    result.error = source + ": too large for tinygltf (4 GiB at most)";
    return result;
  }
  const auto length = static_cast<unsigned int>(bytes.size());
  return parseAndBuild(
      [&](tinygltf::TinyGLTF& loader, tinygltf::Model& model, std::string& err, std::string& warn) {
        return bytes.substr(0, 4) == "glTF"
                   ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), length, "")
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), length, "");
      },
      source, source, true);
}

namespace {

GltfLoadResult buildFile(const tinygltf::Model& model, const std::string& where, const std::string& sceneName, const std::string& warn) {
  GltfLoadResult result;
  const int count = static_cast<int>(model.nodes.size());
  std::vector<int> parent(static_cast<std::size_t>(count), -1);
  for (int i = 0; i < count; ++i)
    for (int child : model.nodes[static_cast<std::size_t>(i)].children) {
      if (child < 0 || child >= count) {
        result.error = where + ": " + nodeLabel(model, i) + " has child " + std::to_string(child) + ", but the file has " +
                       std::to_string(count) + " nodes";
        return result;
      }
      if (child == i || parent[static_cast<std::size_t>(child)] != -1) {
        result.error = where + ": " + nodeLabel(model, child) + (child == i ? " is its own child" : " has two parents") +
                       " (a glTF node hierarchy is a forest)";
        return result;
      }
      parent[static_cast<std::size_t>(child)] = i;
    }
  for (const tinygltf::Scene& s : model.scenes)
    for (int root : s.nodes)
      if (root < 0 || root >= count) {
        result.error = where + ": scene \"" + s.name + "\" names node " + std::to_string(root) + ", but the file has " +
                       std::to_string(count) + " nodes";
        return result;
      }
  // Parents first: depth-first from each root in index order. A node never reached sits on a cycle.
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(count));
  for (int root = 0; root < count; ++root) {
    if (parent[static_cast<std::size_t>(root)] != -1) continue;
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      order.push_back(i);
      const auto& children = model.nodes[static_cast<std::size_t>(i)].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
  }
  if (static_cast<int>(order.size()) != count) {
    std::vector<bool> reached(static_cast<std::size_t>(count), false);
    for (int i : order) reached[static_cast<std::size_t>(i)] = true;
    const int first = static_cast<int>(std::find(reached.begin(), reached.end(), false) - reached.begin());
    result.error = where + ": the node hierarchy has a cycle through " + nodeLabel(model, first);
    return result;
  }

  GltfFile file;
  file.scene.name = sceneName;
  file.scene.policy = "chain";  // glTF's rule: the plain matrix chain
  file.scene.hierarchy.reserve(static_cast<std::size_t>(count));
  std::vector<NodeIndex> indexOf(static_cast<std::size_t>(count), kNoParent);
  std::set<std::string> names;
  for (int i : order) {
    GltfNode node;
    node.gltfIndex = i;
    node.gltfName = model.nodes[static_cast<std::size_t>(i)].name;
    if (std::string error = localMatrix(model, i, node); !error.empty()) {
      result.error = where + ": " + error;
      return result;
    }
    std::string name = node.gltfName.empty() ? "node " + std::to_string(i) : node.gltfName;
    if (names.count(name) != 0) name += "#" + std::to_string(i);
    names.insert(name);
    Hierarchy::Node h;
    h.name = name;
    h.parent = parent[static_cast<std::size_t>(i)] == -1 ? kNoParent : indexOf[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    h.local = hierarchyTransform(node);
    indexOf[static_cast<std::size_t>(i)] = file.scene.hierarchy.add(std::move(h));
    file.nodes.push_back(std::move(node));
  }
  if (!warn.empty()) file.warnings.push_back(firstLine(warn));
  if (std::string error = readAnimations(model, indexOf, file.nodes, file); !error.empty()) {
    result.error = where + ": " + error;
    return result;
  }
  result.file = std::move(file);
  return result;
}

}  // namespace

std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file) {
  std::vector<Mat4<double>> locals;
  locals.reserve(file.nodes.size());
  for (const GltfNode& n : file.nodes) locals.push_back(n.local);
  return gltfChainWorlds(file, locals);
}

std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file, std::span<const Mat4<double>> locals) {
  const Hierarchy& h = file.scene.hierarchy;
  std::vector<Mat4<double>> world(file.nodes.size(), Mat4<double>(1.0));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const Mat4<double>& local = locals[static_cast<std::size_t>(i)];
    world[static_cast<std::size_t>(i)] = h[i].parent == kNoParent ? local : world[static_cast<std::size_t>(h[i].parent)] * local;
  }
  return world;
}

GltfPose sampleGltfPose(const GltfFile& file, const GltfAnimation& animation, double t) {
  GltfPose pose;
  pose.trs.reserve(file.nodes.size());
  for (std::size_t i = 0; i < file.nodes.size(); ++i)
    pose.trs.push_back(file.nodes[i].fromMatrix ? file.scene.hierarchy[static_cast<NodeIndex>(i)].local.cast<double>() : file.nodes[i].trs);
  for (const GltfChannel& c : animation.channels) {
    TransformT<double>& trs = pose.trs[static_cast<std::size_t>(c.node)];
    double v[4] = {};
    sampleChannel(c, t, v);
    if (c.path == GltfPath::translation) trs.position = Vec3<double>(v[0], v[1], v[2]);
    else if (c.path == GltfPath::scale) trs.scale = Vec3<double>(v[0], v[1], v[2]);
    else {
      const Quat<double> q(v[3], v[0], v[1], v[2]);
      const double len = glm::length(q);
      trs.rotation = len > 0.0 ? q / len : Quat<double>(1.0, 0.0, 0.0, 0.0);  // a zero quaternion key: identity
    }
  }
  pose.locals.reserve(file.nodes.size());
  for (std::size_t i = 0; i < file.nodes.size(); ++i)
    pose.locals.push_back(file.nodes[i].fromMatrix ? file.nodes[i].local : toMatrix(pose.trs[i]));
  return pose;
}

Scene gltfPoseScene(const GltfFile& file, const GltfPose& pose) {
  Scene scene = file.scene;
  for (NodeIndex i = 0; i < scene.hierarchy.size(); ++i) scene.hierarchy[i].local = pose.trs[static_cast<std::size_t>(i)].cast<float>();
  return scene;
}

}  // namespace skewlab::io
