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
  // The recurrence needs the parent's P, R, S, not its matrix.
  auto& trs = scratch_;
  trs.resize(static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    trs[i] = node.parent == kNoParent ? node.local : accumulateTrs(trs[node.parent], node.local);
    world[i] = toMatrix(trs[i]);
  }
}

template class TrsChainPolicy<float>;
template class TrsChainPolicy<double>;

}  // namespace skewlab
