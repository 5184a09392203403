// gltf_file: tinygltf's model to a skewlab hierarchy (see gltf_file.hpp).
#include <skewlab/io/gltf/gltf_file.hpp>

#include <skewlab/transform.hpp>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <fstream>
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
  out.local = toMatrix(t);
  return {};
}

/// The hierarchy's TRS for a node: the file's TRS, or the matrix's shear-free T R diag(f k).
TransformT<float> hierarchyTransform(const tinygltf::Model& m, int i, GltfNode& node) {
  const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(i)];
  TransformT<double> t;
  if (!node.fromMatrix) {
    if (!n.translation.empty()) t.position = Vec3<double>(n.translation[0], n.translation[1], n.translation[2]);
    if (!n.rotation.empty()) t.rotation = Quat<double>(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (!n.scale.empty()) t.scale = Vec3<double>(n.scale[0], n.scale[1], n.scale[2]);
    return t.cast<float>();
  }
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

}  // namespace

GltfLoadResult loadGltfFile(const std::filesystem::path& path) {
  GltfLoadResult result;
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.error = where + ": no such file";
    return result;
  }
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  std::string err, warn;
  bool ok = false;
  try {
    ok = isBinary(path) ? loader.LoadBinaryFromFile(&model, &err, &warn, where) : loader.LoadASCIIFromFile(&model, &err, &warn, where);
  } catch (const std::exception& e) {  // its JSON parser's exceptions
    err = e.what();
  }
  if (!ok) {
    result.error = where + ": not a readable glTF file: " + (err.empty() ? std::string("tinygltf refused it") : firstLine(err));
    return result;
  }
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
  file.scene.name = path.stem().string();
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
    h.local = hierarchyTransform(model, i, node);
    indexOf[static_cast<std::size_t>(i)] = file.scene.hierarchy.add(std::move(h));
    file.nodes.push_back(std::move(node));
  }
  if (!warn.empty()) file.warnings.push_back(firstLine(warn));
  result.file = std::move(file);
  return result;
}

std::vector<Mat4<double>> gltfChainWorlds(const GltfFile& file) {
  const Hierarchy& h = file.scene.hierarchy;
  std::vector<Mat4<double>> world(file.nodes.size(), Mat4<double>(1.0));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const Mat4<double>& local = file.nodes[static_cast<std::size_t>(i)].local;
    world[static_cast<std::size_t>(i)] = h[i].parent == kNoParent ? local : world[static_cast<std::size_t>(h[i].parent)] * local;
  }
  return world;
}

}  // namespace skewlab::io
