#pragma once
#include "../policy.hpp"

namespace skewlab {

/// World position, rotation and scale of one node under the pure TRS chain.
template <class Scalar> using WorldTrs = TransformT<Scalar>;

/// The pure TRS chain (the source text's fix): position, rotation and scale accumulate separately,
///   P_w = P_p + R_p (S_p ⊙ P_c),   R_w = R_p R_c,   S_w = S_p ⊙ S_c,
/// and the matrix T(P_w) R(R_w) S(S_w) is built only at the end, so no shear can appear.
/// evaluateInto computes P_w as parentWorld * (P_c, 1), the same quantity (the parent's world is
/// T(P_p) R_p diag(S_p)) in one matrix-vector product; worldTransforms uses the quaternion form of
/// accumulateTrs. The two agree to rounding (a few eps per level).
/// It differs from the matrix chain exactly when a parent with non-uniform scale has a child whose
/// rotation does not map the parent's scale axes onto themselves. See also MatrixChainPolicy.
template <class Scalar> class TrsChainPolicy final : public InheritancePolicy<Scalar> {
 public:
  static constexpr std::string_view kName = "trs";
  std::string_view name() const override { return kName; }
  void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) override;

  /// The accumulated world P, R, S of every node (the quantities before the final matrix).
  std::vector<WorldTrs<Scalar>> worldTransforms(const HierarchyT<Scalar>& h) const;

 private:
  std::vector<WorldTrs<Scalar>> scratch_;  // reused per evaluation: the parents' P, R, S
};

/// One step of the TRS recurrence: a child's world TRS from its parent's world TRS and its local.
template <class Scalar> WorldTrs<Scalar> accumulateTrs(const WorldTrs<Scalar>& parent, const TransformT<Scalar>& local) {
  return {parent.position + parent.rotation * (parent.scale * local.position), parent.rotation * local.rotation,
          parent.scale * local.scale};
}

}  // namespace skewlab
