#pragma once
// Seeded benchmark data shared by every method: affine matrices (regular and near-singular), their
// reference polar factors (double-precision Eigen SVD of the exact stored matrices) and the stretch
// matrices the eigen-solvers are timed on; plus hierarchies of controlled size and depth.
// It does NOT time anything and does NOT depend on core/decompose (the references are Eigen's).
#include <skewlab/hierarchy.hpp>
#include <skewlab/transform.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace skewlab::bench {

/// Which family a data set is: regular (scales log-uniform in [0.1, 10]) or near-singular
/// (one scale 1e-6). Both: random rotation x scale x shear in [-0.5, 0.5], a quarter mirrored.
enum class Family { regular, nearSingular };
inline const char* familyName(Family f) { return f == Family::regular ? "regular" : "near_singular"; }

template <class Scalar> using EMat3 = Eigen::Matrix<Scalar, 3, 3>;

template <class Scalar> EMat3<Scalar> toEigen(const Mat3<Scalar>& m) {
  EMat3<Scalar> e;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) e(r, c) = m[c][r];
  return e;
}
template <class Scalar> Mat3<Scalar> fromEigen(const EMat3<Scalar>& e) {
  Mat3<Scalar> m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = e(r, c);
  return m;
}

/// The same random draws for float and double: matrices are generated in double and rounded.
inline std::vector<Mat4<double>> affineMatrices(std::size_t count, Family family, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  std::vector<Mat4<double>> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Mat3<double> rotation = glm::mat3_cast(glm::normalize(Quat<double>(gauss(rng), gauss(rng), gauss(rng), gauss(rng))));
    Mat3<double> scale(1.0);
    for (int a = 0; a < 3; ++a) scale[a][a] = std::pow(10.0, 2.0 * unit(rng) - 1.0);
    if (family == Family::nearSingular) scale[i % 3][i % 3] = 1e-6;
    Mat3<double> shear(1.0);
    shear[1][0] = unit(rng) - 0.5;
    shear[2][0] = unit(rng) - 0.5;
    shear[2][1] = unit(rng) - 0.5;
    Mat3<double> mirror(1.0);
    if (i % 4 == 0) mirror[0][0] = -1.0;
    Mat4<double> m(rotation * scale * shear * mirror);
    m[3] = Vec4<double>(20 * unit(rng) - 10, 20 * unit(rng) - 10, 20 * unit(rng) - 10, 1.0);
    out[i] = m;
  }
  return out;
}

/// One data set in one scalar type, with its references.
template <class Scalar> struct DataSet {
  Family family;
  std::vector<Mat4<Scalar>> m;          // the inputs
  std::vector<Mat3<double>> polarRef;   // polar factor of linearPart(m[i]) (exact in double), by SVD
  std::vector<Mat3<Scalar>> stretch;    // S = V diag(s) V^T of the same SVD, rounded: eigen-solver input
};

template <class Scalar> DataSet<Scalar> makeDataSet(const std::vector<Mat4<double>>& source, Family family) {
  DataSet<Scalar> d{family, {}, {}, {}};
  d.m.resize(source.size());
  d.polarRef.resize(source.size());
  d.stretch.resize(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    d.m[i] = Mat4<Scalar>(source[i]);
    const EMat3<double> x = toEigen(Mat3<double>(Mat3<Scalar>(d.m[i])));
    const Eigen::JacobiSVD<EMat3<double>> svd(x, Eigen::ComputeFullU | Eigen::ComputeFullV);
    d.polarRef[i] = fromEigen<double>(svd.matrixU() * svd.matrixV().transpose());
    const EMat3<double> s = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
    d.stretch[i] = Mat3<Scalar>(fromEigen<double>(0.5 * (s + s.transpose())));
  }
  return d;
}

/// A forest of `count` nodes in chains of depth + 1 nodes (a root and `depth` descendants, each the
/// child of the previous one), so every node's depth is known and the deepest is `depth`.
/// Locals: random rotation, non-uniform scale log-uniform in [e^-0.1, e^0.1] (products over 1000 levels
/// stay within float range), position in [-1, 1]^3.
/// Built through the public API (reserve + add: O(1) per node with the hierarchy's name index).
template <class Scalar> HierarchyT<Scalar> chainForest(std::size_t count, int depth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  HierarchyT<Scalar> h;
  h.reserve(static_cast<NodeIndex>(count));
  const std::size_t chain = static_cast<std::size_t>(depth) + 1;
  for (std::size_t i = 0; i < count; ++i) {
    NodeT<Scalar> n;
    n.name = "n" + std::to_string(i);
    n.parent = i % chain == 0 ? kNoParent : static_cast<NodeIndex>(i - 1);
    n.local.position = Vec3<Scalar>(Scalar(2 * unit(rng) - 1), Scalar(2 * unit(rng) - 1), Scalar(2 * unit(rng) - 1));
    n.local.rotation = glm::normalize(Quat<Scalar>(Scalar(gauss(rng)), Scalar(gauss(rng)), Scalar(gauss(rng)), Scalar(gauss(rng))));
    n.local.scale = Vec3<Scalar>(Scalar(std::exp(0.2 * unit(rng) - 0.1)), Scalar(std::exp(0.2 * unit(rng) - 0.1)),
                                 Scalar(std::exp(0.2 * unit(rng) - 0.1)));
    h.add(std::move(n));
  }
  return h;
}

}  // namespace skewlab::bench
