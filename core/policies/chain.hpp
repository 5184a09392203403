#pragma once
#include "../policy.hpp"

namespace skewlab {

/// The classic matrix chain: M_world = M_world(parent) * T * R * S.
/// A non-uniformly scaled parent turns a rotated child's orthogonal basis into a skewed one.
/// See also TrsChainPolicy, which never creates shear.
template <class Scalar> class MatrixChainPolicy final : public InheritancePolicy<Scalar> {
 public:
  static constexpr std::string_view kName = "chain";
  std::string_view name() const override { return kName; }
  void evaluateInto(const HierarchyT<Scalar>& h, std::span<Mat4<Scalar>> world) override;
};

}  // namespace skewlab
