#include "trs.hpp"

#include <cassert>

namespace skewlab {

template <class Scalar>
std::vector<WorldTrs<Scalar>> TrsChainPolicy<Scalar>::worldTransforms(const HierarchyT<Scalar>& h) const {
  std::vector<WorldTrs<Scalar>> out(static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    out[i] = node.parent == kNoParent ? node.local : accumulateTrs(out[node.parent], node.local);
  }
  return out;
}

template <class Scalar>
void TrsChainPolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  // R and S follow the recurrence; the position is the parent's world matrix applied to P_c
  // (its linear part is R_p diag(S_p), so that is P_p + R_p (S_p ⊙ P_c): one matrix-vector
  // product instead of a quaternion rotation).
  auto& trs = scratch_;
  trs.resize(static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    if (node.parent == kNoParent) {
      trs[i] = node.local;
    } else {
      const WorldTrs<Scalar>& parent = trs[node.parent];
      trs[i] = {Vec3<Scalar>(world[node.parent] * Vec4<Scalar>(node.local.position, Scalar(1))),
                parent.rotation * node.local.rotation, parent.scale * node.local.scale};
    }
    world[i] = toMatrix(trs[i]);
  }
}

template class TrsChainPolicy<float>;
template class TrsChainPolicy<double>;

}  // namespace skewlab
