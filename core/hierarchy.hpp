#pragma once
// Hierarchy: nodes stored flat, parents always before children, names unique.
#include "transform.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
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
/// A name -> index hash map makes add() and find() O(1) (building N nodes is O(N)); it is kept
/// right by add() and rename(), so a node's name must be changed through rename(), never by
/// assigning to operator[](i).name (that would leave find() answering for the old name).
template <class Scalar> class HierarchyT {
 public:
  using Node = NodeT<Scalar>;

  /// Reserves room for n nodes (the node array and the name index), so n add() calls do not
  /// reallocate.
  void reserve(NodeIndex n) {
    if (n <= 0) return;
    nodes_.reserve(static_cast<std::size_t>(n));
    index_.reserve(static_cast<std::size_t>(n));
  }

  /// Appends a node. Throws HierarchyError if the name is empty or taken, or the parent is not
  /// an existing node (which keeps parents before children). O(1) amortised.
  NodeIndex add(Node node) {
    if (node.name.empty()) throw HierarchyError("node name is empty");
    if (find(node.name)) throw HierarchyError("duplicate node name \"" + node.name + "\"");
    if (node.parent != kNoParent && (node.parent < 0 || node.parent >= size()))
      throw HierarchyError("node \"" + node.name + "\" has a parent index out of range");
    const NodeIndex i = size();
    index_.emplace(node.name, i);
    nodes_.push_back(std::move(node));
    return i;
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

  /// Renames node i. Throws HierarchyError if i is out of range, the name is empty, or another
  /// node already has it (renaming a node to its own name is a no-op). O(1).
  void rename(NodeIndex i, std::string name) {
    if (i < 0 || i >= size()) throw HierarchyError("rename: node index out of range");
    if (name.empty()) throw HierarchyError("node name is empty");
    Node& node = nodes_[static_cast<std::size_t>(i)];
    if (name == node.name) return;
    if (find(name)) throw HierarchyError("duplicate node name \"" + name + "\"");
    index_.erase(node.name);
    index_.emplace(name, i);
    node.name = std::move(name);
  }

  /// Index of the node with this name, if any. O(1).
  std::optional<NodeIndex> find(std::string_view name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

  NodeIndex size() const { return static_cast<NodeIndex>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }
  const Node& operator[](NodeIndex i) const { return nodes_[static_cast<std::size_t>(i)]; }
  /// Mutable access to a node's local transform, shape and rotation form. Do not change name
  /// (use rename) or parent (the invariants are not re-checked).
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
    out.reserve(size());
    for (const Node& n : nodes_)
      out.add(NodeT<Other>{n.name, n.parent, n.local.template cast<Other>(), n.shape, n.rotationForm});
    return out;
  }

 private:
  // Transparent hashing, so find(std::string_view) needs no temporary std::string.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
  };
  std::vector<Node> nodes_;
  std::unordered_map<std::string, NodeIndex, NameHash, std::equal_to<>> index_;
};

using Hierarchy = HierarchyT<float>;

}  // namespace skewlab
