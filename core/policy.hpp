#pragma once
// Inheritance policies: how a node's world transform follows from its parent's.
//
// A policy is one class that evaluates a whole hierarchy in one call, each node after its parent
// (parents come before children, see hierarchy.hpp): most in a single front-to-back pass, the
// decompose policy level by level (every node of one depth, then the next), so that one level's
// products go through the batch together. The cost is O(N) and the virtual call happens once per
// evaluation, not per node. Adding a policy means adding its header and source under
// core/policies/, one row in core/policies/registry.cpp's table (whose size is deduced), and the
// Chinese of its summary (and of a new family's name) as rows of app/text/core_text_zh.def, which
// tests/text/core_text_test.cpp requires; no other policy changes.
#include "hierarchy.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab {

/// World matrices for every node of a hierarchy, indexed like the hierarchy.
template <class Scalar> struct WorldMatrices {
  std::vector<Mat4<Scalar>> world;
};

/// Base of every inheritance policy.
template <class Scalar> class InheritancePolicy {
 public:
  virtual ~InheritancePolicy() = default;

  /// The policy's name as used on the command line and in scene files (e.g. "chain").
  virtual std::string_view name() const = 0;

  /// Writes the world matrix of every node into `world` (world.size() == h.size()), reusing the
  /// caller's buffer so per-frame updates allocate nothing. Stateful policies (temporal ones)
  /// update their state here.
  virtual void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) = 0;

  /// Forgets any state carried between evaluations (a no-op for stateless policies).
  virtual void reset() {}

  /// Per-node inheritance modes, where the engine has them (Blender's Inherit Scale per bone, FBX's
  /// InheritType per node): perNode[i] is the catalogue name of the policy node i follows, or empty
  /// for this policy's own. Node i beyond perNode.size() follows this policy; an empty span clears.
  /// Precondition: every non-empty name is a policy of this policy's family (PolicyInfo::family).
  /// Throws std::invalid_argument naming the node index, both policies and both families otherwise;
  /// the policy keeps its previous modes then. The base accepts only empty names (no per-node modes).
  virtual void setNodeInherit(std::span<const std::string_view> perNode);

  /// Allocating convenience over evaluateInto.
  WorldMatrices<Scalar> evaluate(const HierarchyT<Scalar>& h) {
    WorldMatrices<Scalar> out{std::vector<Mat4<Scalar>>(static_cast<std::size_t>(h.size()))};
    evaluateInto(h, out.world);
    return out;
  }
};

/// Catalogue entry of a policy, for --help text, UI lists and validation. Every field is UTF-8 text
/// (formulas use column vectors, as conventions.hpp; W world, P parent world, node local (t, R, s)).
struct PolicyInfo {
  std::string_view name;     ///< as on the command line and in scene files, e.g. "blender-full"
  std::string_view summary;  ///< one line for --help
  std::string_view family;   ///< who uses it: "skewlab text", "Blender", "Maya", "FBX", "Unreal"; per-node
                             ///< overrides (setNodeInherit) must stay within one family
  std::string_view setting;  ///< the engine's own name of the setting, e.g. "Inherit Scale: Full"
  std::string_view formula;  ///< the world matrix it computes, plain text
  std::string_view source;   ///< where the rule is read from: file and function (or document)
};

/// Every policy the library provides, in presentation order. UIs list from here.
std::span<const PolicyInfo> policyCatalog();

/// The catalogue row of a policy, or nullptr if the name is unknown.
const PolicyInfo* findPolicyInfo(std::string_view name);

/// A new policy object by name, or nullptr if the name is unknown.
template <class Scalar> std::unique_ptr<InheritancePolicy<Scalar>> makePolicy(std::string_view name);

/// Why policy `inherit` cannot override `scenePolicy` on one node, as one line naming both policies
/// and both families; empty when it can (empty `inherit`, the same name, or another mode of a family
/// with per-node modes). The answer is the scene policy's own setNodeInherit's, so this holds no
/// copy of the family rule. Unknown names are reported as such.
std::string nodeInheritError(std::string_view scenePolicy, std::string_view inherit);

/// Passes every node's `inherit` field to policy.setNodeInherit (one name per node, empty for none).
/// Throws std::invalid_argument as setNodeInherit does (the message names the node index); call it
/// after makePolicy and again whenever the policy or the nodes' overrides change.
template <class Scalar> void applyNodeInherit(InheritancePolicy<Scalar>& policy, const HierarchyT<Scalar>& h) {
  std::vector<std::string_view> names;
  names.reserve(static_cast<std::size_t>(h.size()));
  bool any = false;
  for (const auto& n : h.nodes()) {
    names.emplace_back(n.inherit);
    any = any || !n.inherit.empty();
  }
  if (!any) names.clear();
  policy.setNodeInherit(names);
}

/// Convenience: one stateless evaluation by name. Throws std::invalid_argument for an unknown name.
template <class Scalar> WorldMatrices<Scalar> evaluateWorld(const HierarchyT<Scalar>& h, std::string_view policyName);

}  // namespace skewlab
