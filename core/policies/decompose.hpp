#pragma once
// The multiply-then-decompose policies: the source text's GetWorldMatrix with decomp_affine, once
// with Shoemake's identity-referenced snuggle and once with a frame-to-frame (temporal) snuggle.
// They do NOT change how locals are built (T R S, transform.hpp) and do NOT touch nodes whose parent
// is a scaled rotation.
#include "../policy.hpp"

#include "../decompose/affine.hpp"

#include <vector>

namespace skewlab {

/// True when the linear part L of a parent's world matrix is NOT a scaled rotation/reflection,
/// i.e. its polar stretch S = (L^T L)^{1/2} is not a multiple of I. Tested on the Gram matrix
/// G = L^T L (S is a multiple of I iff G is; G needs no iteration):
///   non-uniform  <=>  ||G - (tr G / 3) I||_F > 128 eps (tr G / 3).
/// 128 eps: G's entries carry ~3 eps of their own rounding on top of the ~6 eps of a quaternion-built
/// rotation and ~3 eps per level of a matrix chain; 128 covers chains ~10 deep with a 3x margin,
/// while a real non-uniform scale (1 + 1e-5 in float already gives ~2e-5 >> 128 eps) is caught.
/// Degenerate input: a NaN/Inf matrix counts as non-uniform (and its decomposition reports not_finite);
/// L == 0 counts as uniform (nothing to fix).
template <class Scalar> bool hasNonUniformScale(const Mat4<Scalar>& world);

/// World = parentWorld * local; when the parent's world has non-uniform scale (hasNonUniformScale),
/// the product is decomposed (affineDecompose, snuggle referenced to identity) and replaced by the
/// shear-free T R diag(f k) (recomposeShearFree). Descendants inherit the rebuilt matrix. One
/// front-to-back pass. A product that fails to decompose (status not_finite) is kept as is.
/// See also TemporalDecomposePolicy, TrsChainPolicy, MatrixChainPolicy.
template <class Scalar> class DecomposePolicy final : public InheritancePolicy<Scalar> {
 public:
  static constexpr std::string_view kName = "decompose";
  std::string_view name() const override { return kName; }
  void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) override;
};

/// As DecomposePolicy, but each node's snuggle reference is its own stretch rotation U from the
/// previous evaluation, so U (and which stretch goes on which axis) changes continuously while the
/// scene is animated. State: one U per node index, valid only if that node was decomposed in the
/// previous evaluation (otherwise the reference is identity). reset() clears it; so does evaluating
/// a hierarchy of a different size.
/// See also DecomposePolicy, snuggle.
template <class Scalar> class TemporalDecomposePolicy final : public InheritancePolicy<Scalar> {
 public:
  static constexpr std::string_view kName = "decompose-temporal";
  std::string_view name() const override { return kName; }
  void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) override;
  void reset() override;

 private:
  std::vector<Mat3<Scalar>> previousU_;
  std::vector<char> hasPrevious_;  // char, not bool: a plain per-node flag array
};

}  // namespace skewlab
