// The catalogue of inheritance policies: one row per policy.
#include "chain.hpp"
#include "decompose.hpp"
#include "trs.hpp"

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

template <template <class> class P> PolicyRow row(std::string_view summary) {
  return {{P<float>::kName, summary},
          [] { return std::unique_ptr<InheritancePolicy<float>>(new P<float>()); },
          [] { return std::unique_ptr<InheritancePolicy<double>>(new P<double>()); }};
}

const std::array<PolicyRow, 4>& rows() {
  static const std::array<PolicyRow, 4> table{
      row<MatrixChainPolicy>("M_world = M_parent * T R S; a non-uniform parent scale skews rotated children"),
      row<TrsChainPolicy>("accumulate position, rotation and scale separately; build T R S at the end"),
      row<DecomposePolicy>("multiply, then rebuild T R diag(f k) when the parent scale is non-uniform"),
      row<TemporalDecomposePolicy>("as decompose, but each node's stretch frame follows its previous frame"),
  };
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

}  // namespace skewlab
