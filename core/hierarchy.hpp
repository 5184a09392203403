#pragma once
// Hierarchy: nodes stored flat, parents always before children, names unique.
#include "transform.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab {

/// Index of a node inside a Hierarchy; kNoParent marks a root.
using NodeIndex = std::int32_t;
inline constexpr NodeIndex kNoParent = -1;

/// The rectangle drawn for a node, in the node's local XY plane, centred on its origin.
struct Shape {
  float width = 1.0f;
  float height = 1.0f;
};

/// How a node's rotation was authored, so a saved scene keeps the author's form.
enum class RotationForm { euler, quaternion };

/// One node: a name, its parent (or kNoParent), its local transform and its shape.
template <class Scalar> struct NodeT {
  std::string name;
  NodeIndex parent = kNoParent;
  TransformT<Scalar> local;
  Shape shape;
  RotationForm rotationForm = RotationForm::euler;
};

/// Thrown by Hierarchy's mutators when an edit would break its invariants.
class HierarchyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A flat array of nodes in which every parent index is smaller than its child's index, and
/// names are unique and non-empty. These invariants let a world pass run once, front to back.
template <class Scalar> class HierarchyT {
 public:
  using Node = NodeT<Scalar>;

  /// Appends a node. Throws HierarchyError if the name is empty or taken, or the parent is not
  /// an existing node (which keeps parents before children).
  NodeIndex add(Node node) {
    if (node.name.empty()) throw HierarchyError("node name is empty");
    if (find(node.name)) throw HierarchyError("duplicate node name \"" + node.name + "\"");
    if (node.parent != kNoParent && (node.parent < 0 || node.parent >= size()))
      throw HierarchyError("node \"" + node.name + "\" has a parent index out of range");
    nodes_.push_back(std::move(node));
    return size() - 1;
  }

  /// Convenience: add(name, parent name or "" for a root, transform, shape).
  NodeIndex add(std::string name, std::string_view parentName, const TransformT<Scalar>& local,
                Shape shape = {}) {
    NodeIndex parent = kNoParent;
    if (!parentName.empty()) {
      auto p = find(parentName);
      if (!p) throw HierarchyError("unknown parent \"" + std::string(parentName) + "\"");
      parent = *p;
    }
    return add(Node{std::move(name), parent, local, shape});
  }

  /// Index of the node with this name, if any. O(N).
  std::optional<NodeIndex> find(std::string_view name) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].name == name) return static_cast<NodeIndex>(i);
    return std::nullopt;
  }

  NodeIndex size() const { return static_cast<NodeIndex>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }
  const Node& operator[](NodeIndex i) const { return nodes_[static_cast<std::size_t>(i)]; }
  Node& operator[](NodeIndex i) { return nodes_[static_cast<std::size_t>(i)]; }
  const std::vector<Node>& nodes() const { return nodes_; }

  /// Depth of node i: 0 for a root.
  int depth(NodeIndex i) const {
    int d = 0;
    for (NodeIndex p = (*this)[i].parent; p != kNoParent; p = (*this)[p].parent) ++d;
    return d;
  }

  template <class Other> HierarchyT<Other> cast() const {
    HierarchyT<Other> out;
    for (const Node& n : nodes_)
      out.add(NodeT<Other>{n.name, n.parent, n.local.template cast<Other>(), n.shape, n.rotationForm});
    return out;
  }

 private:
  std::vector<Node> nodes_;
};

using Hierarchy = HierarchyT<float>;

}  // namespace skewlab
