#include "chain.hpp"

#include <cassert>

namespace skewlab {

template <class Scalar>
void MatrixChainPolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    const Mat4<Scalar> local = toMatrix(node.local);
    world[i] = node.parent == kNoParent ? local : world[node.parent] * local;
  }
}

template class MatrixChainPolicy<float>;
template class MatrixChainPolicy<double>;

}  // namespace skewlab
