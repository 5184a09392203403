// Multiply-then-decompose inheritance: identity-referenced and temporal snuggle.
#include "decompose.hpp"

#include "../decompose/matrix_util.hpp"

#include <cassert>

namespace skewlab {

template <class Scalar> bool hasNonUniformScale(const Mat4<Scalar>& world) {
  const Mat3<Scalar> l = linearPart(world);
  // Normalise first (exact powers of two): the Gram matrix of a 1e30-scaled float matrix overflows.
  const Scalar big = decompose_detail::maxAbs(l);
  if (!std::isfinite(big)) return true;
  if (big == Scalar(0)) return false;
  const Mat3<Scalar> ln = decompose_detail::scaledByPow2(l, -decompose_detail::binaryExponent(big));
  const Mat3<Scalar> gram = glm::transpose(ln) * ln;
  const Scalar mean = (gram[0][0] + gram[1][1] + gram[2][2]) / Scalar(3);
  const Scalar deviation = decompose_detail::frobeniusNorm(gram - Mat3<Scalar>(mean));
  return !(deviation <= Scalar(128) * std::numeric_limits<Scalar>::epsilon() * mean);
}

template <class Scalar>
void DecomposePolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    const Mat4<Scalar> local = toMatrix(node.local);
    if (node.parent == kNoParent) {
      world[i] = local;
      continue;
    }
    const Mat4<Scalar>& parent = world[node.parent];
    world[i] = parent * local;
    if (!hasNonUniformScale(parent)) continue;
    const AffineDecomposition<Scalar> d = affineDecompose(world[i]);
    if (d.status != DecomposeStatus::not_finite) world[i] = recomposeShearFree(d);
  }
}

template <class Scalar>
void TemporalDecomposePolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  const auto n = static_cast<std::size_t>(h.size());
  if (previousU_.size() != n) {  // a different scene (or the first call): no valid history
    previousU_.assign(n, Mat3<Scalar>(Scalar(1)));
    hasPrevious_.assign(n, 0);
  }
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    const Mat4<Scalar> local = toMatrix(node.local);
    const auto slot = static_cast<std::size_t>(i);
    if (node.parent == kNoParent) {
      world[i] = local;
      hasPrevious_[slot] = 0;
      continue;
    }
    const Mat4<Scalar>& parent = world[node.parent];
    world[i] = parent * local;
    if (!hasNonUniformScale(parent)) {
      hasPrevious_[slot] = 0;
      continue;
    }
    AffineOptions options;
    if (hasPrevious_[slot]) options.snuggleReference = Mat3<double>(previousU_[slot]);
    const AffineDecomposition<Scalar> d = affineDecompose(world[i], options);
    if (d.status == DecomposeStatus::not_finite) {
      hasPrevious_[slot] = 0;
      continue;
    }
    world[i] = recomposeShearFree(d);
    previousU_[slot] = d.U;
    hasPrevious_[slot] = 1;
  }
}

template <class Scalar> void TemporalDecomposePolicy<Scalar>::reset() {
  previousU_.clear();
  hasPrevious_.clear();
}

template bool hasNonUniformScale(const Mat4<float>&);
template bool hasNonUniformScale(const Mat4<double>&);
template class DecomposePolicy<float>;
template class DecomposePolicy<double>;
template class TemporalDecomposePolicy<float>;
template class TemporalDecomposePolicy<double>;

}  // namespace skewlab
