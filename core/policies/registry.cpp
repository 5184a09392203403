// The catalogue of inheritance policies: one row per policy.
#include "blender.hpp"
#include "chain.hpp"
#include "decompose.hpp"
#include "engine_modes.hpp"
#include "fbx.hpp"
#include "maya.hpp"
#include "trs.hpp"
#include "unreal.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace skewlab {
namespace {

template <class Scalar> using Factory = std::unique_ptr<InheritancePolicy<Scalar>> (*)();

struct PolicyRow {
  PolicyInfo info;
  Factory<float> makeFloat;
  Factory<double> makeDouble;
};

struct Text {
  std::string_view summary, family, setting, formula, source;
};

PolicyRow row(std::string_view name, const Text& t, Factory<float> f, Factory<double> d) {
  return {{name, t.summary, t.family, t.setting, t.formula, t.source}, f, d};
}

template <template <class> class P> PolicyRow row(const Text& t) {
  return row(P<float>::kName, t, [] { return std::unique_ptr<InheritancePolicy<float>>(new P<float>()); },
             [] { return std::unique_ptr<InheritancePolicy<double>>(new P<double>()); });
}

/// A row of a family policy with a mode (BlenderBonePolicy, FbxInheritPolicy): its name is the mode's.
template <template <class> class P, auto M> PolicyRow modalRow(const Text& t) {
  return row(P<float>(M).name(), t, [] { return std::unique_ptr<InheritancePolicy<float>>(new P<float>(M)); },
             [] { return std::unique_ptr<InheritancePolicy<double>>(new P<double>(M)); });
}

constexpr std::string_view kText = "skewlab text";
constexpr std::string_view kBlenderSource =
    "blender/blender source/blender/blenkernel/intern/armature.cc: BKE_bone_parent_transform_calc_from_matrices, "
    "BKE_bone_parent_transform_apply; blenlib/intern/math_matrix_c.cc: orthogonalize_m4_stable, normalize_m4_ex";
constexpr std::string_view kFbxSource =
    "FBX SDK FbxTransform::EInheritType; evaluation: ufbx/ufbx ufbx.c ufbxi_update_node";

const auto& rows() {
  static const auto table = std::to_array<PolicyRow>({
      row<MatrixChainPolicy>({"M_world = M_parent * T R S; a non-uniform parent scale skews rotated children", kText,
                              "the matrix chain (the text's problem)", "W = P · T(t) R S",
                              "core/policies/chain.cpp MatrixChainPolicy::evaluateInto"}),
      row<TrsChainPolicy>({"accumulate position, rotation and scale separately; build T R S at the end", kText,
                           "the TRS chain (the text's first fix)",
                           "W = T(P·t) · R_P R · diag(s_P ⊙ s), world (R, s) accumulated separately",
                           "core/policies/trs.cpp TrsChainPolicy::evaluateInto"}),
      row<DecomposePolicy>({"multiply, then rebuild T R diag(f k) when the parent scale is non-uniform", kText,
                            "multiply then decompose (the text's second fix)",
                            "W = T R diag(f k) of the affine decomposition of P · T(t) R S, when P's scale is non-uniform",
                            "core/policies/decompose.cpp DecomposePolicy::evaluateInto"}),
      row<TemporalDecomposePolicy>({"as decompose, but each node's stretch frame follows its previous frame", kText,
                                    "multiply then decompose, temporal snuggle",
                                    "as decompose, the stretch frame U snuggled to the node's previous U",
                                    "core/policies/decompose.cpp TemporalDecomposePolicy::evaluateInto"}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::full>({"Blender bone, Inherit Scale Full: the matrix chain", "Blender",
                                             "Inherit Scale: Full", "W = P · T(t) · R S", kBlenderSource}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::fixShear>(
          {"Blender bone, Inherit Scale Fix Shear: parent 3x3 orthogonalised about Y, volume kept", "Blender",
           "Inherit Scale: Fix Shear", "W = [ orthoY(P₃) · R S | P·t ], orthoY keeps Y and det P₃", kBlenderSource}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::aligned>(
          {"Blender bone, Inherit Scale Aligned: parent scale applied along the child's own axes", "Blender",
           "Inherit Scale: Aligned", "W = [ N(orthoY(P₃)) · R S · diag(ℓ) | P·t ], ℓ = column lengths of orthoY(P₃)",
           kBlenderSource}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::average>(
          {"Blender bone, Inherit Scale Average: the parent's volume scale, uniformly", "Blender",
           "Inherit Scale: Average", "W = [ ∛|det P₃| · orthonormalY(P₃) · R S | P·t ]", kBlenderSource}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::none>({"Blender bone, Inherit Scale None: parent rotation only", "Blender",
                                             "Inherit Scale: None", "W = [ orthonormalY(P₃) · R S | P·t ]",
                                             kBlenderSource}),
      modalRow<BlenderBonePolicy, BlenderInheritScale::noneLegacy>(
          {"Blender bone, Inherit Scale None (Legacy): parent columns normalised, shear kept", "Blender",
           "Inherit Scale: None (Legacy)", "W = [ N(P₃) · R S | P·t ], N makes each column unit", kBlenderSource}),
      row<MayaSegmentScaleCompensatePolicy>(
          {"Maya joints, segmentScaleCompensate on: the parent's scale moves the child but does not scale it",
           "Maya", "joint: segmentScaleCompensate on",
           "W = U_P · T(s_P ⊙ t) · R S, U = W without its own scale (= P · T(t) · diag(s_P)⁻¹ · R S)",
           "Autodesk Maya joint node documentation: [S][RO][R][JO][IS][T] (row vectors)"}),
      modalRow<FbxInheritPolicy, FbxInheritType::rsrs>({"FBX InheritType eInheritRSrs (the default): the matrix chain", "FBX",
                                    "InheritType: eInheritRSrs", "W = P · T(t) R S", kFbxSource}),
      modalRow<FbxInheritPolicy, FbxInheritType::rrss>(
          {"FBX InheritType eInheritRrSs: parent scale applied after the child's rotation, component-wise", "FBX",
           "InheritType: eInheritRrSs",
           "W = U_P · T(σ_P ⊙ t) R · diag(σ), σ = σ_P ⊙ s, U = W without its scale", kFbxSource}),
      modalRow<FbxInheritPolicy, FbxInheritType::rrs>(
          {"FBX InheritType eInheritRrs: the parent's scale moves the child but does not scale it", "FBX",
           "InheritType: eInheritRrs",
           "W = U_P · T(σ_P ⊙ t) R · diag(σ), σ = s ⊙ σ_Q (Q the parent's scale node; 1 in an all-Rrs chain)",
           kFbxSource}),
      row<UnrealTransformPolicy>(
          {"Unreal FTransform multiply: TRS accumulated; a negative scale goes through a matrix and re-extracts",
           "Unreal", "FTransform * FTransform",
           "scales ≥ 0: W = T(P·t) · R_P R · diag(s_P ⊙ s); any < 0: R_W re-extracted from sign-fixed unit columns of P·T(t)RS",
           "Unreal Engine TTransform::Multiply (TransformNonVectorized.h), documented behaviour; source not public"}),
  });
  return table;
}

}  // namespace

std::span<const PolicyInfo> policyCatalog() {
  static const auto infos = [] {
    std::array<PolicyInfo, std::tuple_size_v<std::decay_t<decltype(rows())>>> out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rows()[i].info;
    return out;
  }();
  return infos;
}

const PolicyInfo* findPolicyInfo(std::string_view name) {
  for (const auto& r : rows())
    if (r.info.name == name) return &r.info;
  return nullptr;
}

namespace {
// `inherit "X" ...` without the node: the one wording of a refused override.
std::string inheritMismatchText(std::string_view self, std::string_view requested) {
  const PolicyInfo* mine = findPolicyInfo(self);
  const PolicyInfo* theirs = findPolicyInfo(requested);
  const std::string what = "inherit \"" + std::string(requested) + "\"";
  if (!theirs) return what + " is not a policy";
  if (mine && theirs->family == mine->family)
    return what + ": the scene's policy \"" + std::string(self) + "\" has no per-node modes";
  return what + " (" + std::string(theirs->family) + ") is not of the family of the scene's policy \"" + std::string(self) +
         "\" (" + std::string(mine ? mine->family : std::string_view("?")) + ")";
}
}  // namespace

void throwNodeInheritMismatch(std::size_t node, std::string_view self, std::string_view requested) {
  throw std::invalid_argument("node " + std::to_string(node) + ": " + inheritMismatchText(self, requested));
}

template <class Scalar> void InheritancePolicy<Scalar>::setNodeInherit(std::span<const std::string_view> perNode) {
  for (std::size_t i = 0; i < perNode.size(); ++i)
    if (!perNode[i].empty() && perNode[i] != name()) throwNodeInheritMismatch(i, name(), perNode[i]);
}

template void InheritancePolicy<float>::setNodeInherit(std::span<const std::string_view>);
template void InheritancePolicy<double>::setNodeInherit(std::span<const std::string_view>);

template <> std::unique_ptr<InheritancePolicy<float>> makePolicy<float>(std::string_view name) {
  for (const auto& r : rows())
    if (r.info.name == name) return r.makeFloat();
  return nullptr;
}

template <> std::unique_ptr<InheritancePolicy<double>> makePolicy<double>(std::string_view name) {
  for (const auto& r : rows())
    if (r.info.name == name) return r.makeDouble();
  return nullptr;
}

template <class Scalar> WorldMatrices<Scalar> evaluateWorld(const HierarchyT<Scalar>& h, std::string_view policyName) {
  auto policy = makePolicy<Scalar>(policyName);
  if (!policy) throw std::invalid_argument("unknown policy \"" + std::string(policyName) + "\"");
  return policy->evaluate(h);
}

template WorldMatrices<float> evaluateWorld(const HierarchyT<float>&, std::string_view);
template WorldMatrices<double> evaluateWorld(const HierarchyT<double>&, std::string_view);

std::string nodeInheritError(std::string_view scenePolicy, std::string_view inherit) {
  if (inherit.empty()) return {};
  auto policy = makePolicy<float>(scenePolicy);
  if (!policy) return "the scene's policy \"" + std::string(scenePolicy) + "\" is not a policy";
  try {
    const std::string_view one[] = {inherit};
    policy->setNodeInherit(one);
  } catch (const std::invalid_argument&) {
    return inheritMismatchText(scenePolicy, inherit);
  }
  return {};
}

}  // namespace skewlab
