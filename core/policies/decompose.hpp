#pragma once
// The multiply-then-decompose policies: the source text's GetWorldMatrix with decomp_affine, once
// with Shoemake's identity-referenced snuggle and once with a frame-to-frame (temporal) snuggle.
// They do NOT change how locals are built (T R S, transform.hpp) and do NOT touch nodes whose parent
// is a scaled rotation.
#include "../policy.hpp"

#include "../decompose/affine.hpp"
#include "../decompose/batch.hpp"

#include <optional>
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
/// shear-free T R diag(f k) (recomposeShearFree). Descendants inherit the rebuilt matrix. A product
/// that fails to decompose (status not_finite) is kept as is.
/// Evaluation order: level by level (all nodes of depth 0, then depth 1, ...; a node depends only on
/// its parent, one level up), and the products of one level that need decomposing go through
/// rebuildShearFreeBatch together, so float hierarchies use the widest SIMD kernel available (AVX-512, AVX2).
/// With BatchKernel::scalar (and always for double) every node is bit-identical to the front-to-back
/// per-node loop recomposeShearFree(affineDecompose(parentWorld * local)); with a SIMD kernel each
/// rebuilt node differs from that, given the same parent world, only by the kernel's rounding
/// (batch.hpp; near-ties of the snuggle are decided by the scalar path).
/// hasNonUniformScale is evaluated once per parent, not once per child.
/// See also TemporalDecomposePolicy, TrsChainPolicy, MatrixChainPolicy, rebuildShearFreeBatch.
template <class Scalar> class DecomposePolicy final : public InheritancePolicy<Scalar> {
 public:
  static constexpr std::string_view kName = "decompose";
  /// kernel: how each level's batch is decomposed (see batch.hpp); automatic picks the widest available (avx512, avx2, scalar).
  explicit DecomposePolicy(BatchKernel kernel = BatchKernel::automatic) : batch_{kernel} {}
  std::string_view name() const override { return kName; }
  void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) override;

 private:
  BatchOptions batch_;
  // Scratch reused between evaluations (no state is carried: the result depends on h alone).
  std::vector<int> depth_;
  std::vector<std::size_t> levelStart_;  // nodes of depth d are order_[levelStart_[d] .. levelStart_[d + 1])
  std::vector<NodeIndex> order_;         // node indices sorted by depth, index order within a depth
  std::vector<signed char> scaleClass_;  // per node as a parent: 0 not yet known, 1 uniform, 2 non-uniform
  std::vector<NodeIndex> pending_;       // this level's nodes whose product is decomposed
  std::vector<Mat4<Scalar>> products_;   // their products, rebuilt in place
};

/// One node's temporal-snuggle history, the one rule TemporalDecomposePolicy keeps per node and the
/// app's Snuggle lesson keeps for the selected node: the snuggle reference for the next decomposition
/// is the previous decomposition's U; there is none (identity) at the start, after reset(), and after
/// a decomposition that came out not_finite (its U is nothing to follow).
template <class Scalar> class TemporalSnuggle {
 public:
  /// AffineOptions::snuggleReference for the next decomposition (nullopt: identity).
  std::optional<Mat3<double>> reference() const {
    return hasPrevious_ ? std::optional<Mat3<double>>(Mat3<double>(previousU_)) : std::nullopt;
  }
  /// After decomposing: d's U is the next reference, or there is none when d is not_finite.
  void record(const AffineDecomposition<Scalar>& d) {
    hasPrevious_ = d.status != DecomposeStatus::not_finite;
    if (hasPrevious_) previousU_ = d.U;
  }
  void reset() { hasPrevious_ = false; }

 private:
  Mat3<Scalar> previousU_{Scalar(1)};
  bool hasPrevious_ = false;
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
  std::vector<TemporalSnuggle<Scalar>> history_;  // per node index
  std::vector<signed char> scaleClass_;  // scratch, as DecomposePolicy's
};

}  // namespace skewlab
