// Multiply-then-decompose inheritance: identity-referenced and temporal snuggle.
#include "decompose.hpp"

#include "../decompose/detail/matrix_util.hpp"
#include "../decompose/detail/tolerances.hpp"

#include <algorithm>
#include <cassert>

namespace skewlab {

template <class Scalar> bool hasNonUniformScale(const Mat4<Scalar>& world) {
  using namespace detail;
  const Mat3<Scalar> l = linearPart(world);
  // Normalise first (exact powers of two) unless the entries are in the range where that changes
  // nothing: the Gram matrix of a 1e30-scaled float matrix overflows. The test is scale-invariant.
  const Scalar big = maxAbs(l);
  if (!std::isfinite(big)) return true;
  if (big == Scalar(0)) return false;
  const Mat3<Scalar> ln = inUnscaledRange(big) ? l : scaledByPow2(l, -binaryExponent(big));
  const Mat3<Scalar> gram = glm::transpose(ln) * ln;
  const Scalar mean = (gram[0][0] + gram[1][1] + gram[2][2]) / Scalar(3);
  const Scalar deviation = frobeniusNorm(gram - Mat3<Scalar>(mean));
  return !(deviation <= Scalar(kUniformScaleEps) * std::numeric_limits<Scalar>::epsilon() * mean);
}

namespace {

// hasNonUniformScale(world[parent]), computed once per parent and cached in `scaleClass`
// (0 = not yet known). The parent's world must be final.
template <class Scalar>
bool parentNonUniform(NodeIndex parent, std::span<const Mat4<Scalar>> world, std::vector<signed char>& scaleClass) {
  signed char& c = scaleClass[static_cast<std::size_t>(parent)];
  if (c == 0) c = hasNonUniformScale(world[static_cast<std::size_t>(parent)]) ? 2 : 1;
  return c == 2;
}

// Node indices sorted by depth (a counting sort, stable: index order within a depth).
template <class Scalar>
void sortByDepth(const HierarchyT<Scalar>& h, std::vector<int>& depth, std::vector<std::size_t>& levelStart,
                 std::vector<NodeIndex>& order) {
  const auto n = static_cast<std::size_t>(h.size());
  depth.resize(n);
  int maxDepth = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const NodeIndex p = h[static_cast<NodeIndex>(i)].parent;
    depth[i] = p == kNoParent ? 0 : depth[static_cast<std::size_t>(p)] + 1;  // parents come first
    maxDepth = std::max(maxDepth, depth[i]);
  }
  levelStart.assign(n == 0 ? 1 : static_cast<std::size_t>(maxDepth) + 2, 0);
  for (std::size_t i = 0; i < n; ++i) ++levelStart[static_cast<std::size_t>(depth[i]) + 1];
  for (std::size_t d = 1; d < levelStart.size(); ++d) levelStart[d] += levelStart[d - 1];
  order.resize(n);
  std::vector<std::size_t> fill(levelStart.begin(), levelStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[static_cast<std::size_t>(depth[i])]++] = static_cast<NodeIndex>(i);
}

}  // namespace

template <class Scalar>
void DecomposePolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  sortByDepth(h, depth_, levelStart_, order_);
  scaleClass_.assign(static_cast<std::size_t>(h.size()), 0);
  for (std::size_t level = 0; level + 1 < levelStart_.size(); ++level) {
    // Gather: every node of this level gets parentWorld * local; those under a non-uniform parent
    // are queued for the batch.
    pending_.clear();
    products_.clear();
    for (std::size_t j = levelStart_[level]; j < levelStart_[level + 1]; ++j) {
      const NodeIndex i = order_[j];
      const auto& node = h[i];
      const Mat4<Scalar> local = toMatrix(node.local);
      if (node.parent == kNoParent) {
        world[i] = local;
        continue;
      }
      const Mat4<Scalar> product = world[node.parent] * local;
      if (!parentNonUniform<Scalar>(node.parent, world, scaleClass_)) {
        world[i] = product;
        continue;
      }
      pending_.push_back(i);
      products_.push_back(product);
    }
    // Rebuild in place (not_finite products are kept as they are), then scatter.
    rebuildShearFreeBatch<Scalar>(products_, products_, batch_);
    for (std::size_t j = 0; j < pending_.size(); ++j) world[pending_[j]] = products_[j];
  }
}

template <class Scalar>
void TemporalDecomposePolicy<Scalar>::evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) {
  assert(world.size() == static_cast<std::size_t>(h.size()));
  const auto n = static_cast<std::size_t>(h.size());
  if (history_.size() != n) history_.assign(n, {});  // a different scene (or the first call): no valid history
  scaleClass_.assign(n, 0);
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const auto& node = h[i];
    const Mat4<Scalar> local = toMatrix(node.local);
    const auto slot = static_cast<std::size_t>(i);
    if (node.parent == kNoParent) {
      world[i] = local;
      history_[slot].reset();
      continue;
    }
    world[i] = world[node.parent] * local;
    if (!parentNonUniform<Scalar>(node.parent, world, scaleClass_)) {
      history_[slot].reset();
      continue;
    }
    AffineOptions options;  // the defaults: factors only, no residuals or candidate angles
    options.snuggleReference = history_[slot].reference();
    const AffineDecomposition<Scalar> d = affineDecompose(world[i], options);
    history_[slot].record(d);
    if (d.status == DecomposeStatus::not_finite) continue;  // kept as is
    world[i] = recomposeShearFree(d);
  }
}

template <class Scalar> void TemporalDecomposePolicy<Scalar>::reset() { history_.clear(); }

template bool hasNonUniformScale(const Mat4<float>&);
template bool hasNonUniformScale(const Mat4<double>&);
template class DecomposePolicy<float>;
template class DecomposePolicy<double>;
template class TemporalDecomposePolicy<float>;
template class TemporalDecomposePolicy<double>;

}  // namespace skewlab
