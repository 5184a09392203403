#pragma once
// Shared helpers for skewlab's tests (core, CLI and the fuzz checker): the one seeded random source,
// the one eps, Frobenius norm and finiteness test. Written with glm only, independently of core's
// own numerical helpers (core/decompose/detail/matrix_util.hpp), so a test never checks core against itself.
#include <skewlab/hierarchy.hpp>
#include <skewlab/transform.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

namespace skewlab::test {

/// Machine epsilon of Scalar.
template <class Scalar> constexpr Scalar eps() { return std::numeric_limits<Scalar>::epsilon(); }

/// Frobenius norm sqrt(sum m_ij^2) of a glm matrix, accumulated and returned in Acc (default: the
/// matrix's own scalar type; frobenius<double>(m) for a double reference of a float matrix,
/// frobenius<long double> for the fuzz checker). Unguarded: entries near the overflow range overflow.
template <class Acc = void, int C, int R, class Scalar> auto frobenius(const glm::mat<C, R, Scalar>& m) {
  using A = std::conditional_t<std::is_void_v<Acc>, Scalar, Acc>;
  A s = 0;
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) s += A(m[c][r]) * A(m[c][r]);
  return std::sqrt(s);
}

/// Whether every entry of a glm matrix or vector is finite.
template <int C, int R, class Scalar> bool allFinite(const glm::mat<C, R, Scalar>& m) {
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}
template <int N, class Scalar> bool allFinite(const glm::vec<N, Scalar>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// Largest absolute entry of a - b.
template <int C, int R, class Scalar> Scalar maxAbsDiff(const glm::mat<C, R, Scalar>& a, const glm::mat<C, R, Scalar>& b) {
  Scalar m = 0;
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
  return m;
}

/// Deterministic random source for property tests (the only one). Every test states its seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

  /// A uniformly distributed unit quaternion (Shoemake's subgroup algorithm).
  template <class Scalar> Quat<Scalar> rotation() {
    const double u1 = uniform(0, 1), u2 = uniform(0, 2 * M_PI), u3 = uniform(0, 2 * M_PI);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return glm::normalize(Quat<Scalar>(Scalar(a * std::sin(u2)), Scalar(a * std::cos(u2)), Scalar(b * std::sin(u3)),
                                       Scalar(b * std::cos(u3))));
  }
  template <class Scalar> Vec3<Scalar> vec3(double lo, double hi) {
    return {Scalar(uniform(lo, hi)), Scalar(uniform(lo, hi)), Scalar(uniform(lo, hi))};
  }
  /// Log-uniform in [lo, hi].
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

  template <class Scalar> TransformT<Scalar> transform(bool uniformScale) {
    TransformT<Scalar> t;
    t.position = vec3<Scalar>(-3, 3);
    t.rotation = rotation<Scalar>();
    if (uniformScale) {
      t.scale = Vec3<Scalar>(Scalar(logUniform(0.5, 2)));
    } else {
      t.scale = {Scalar(logUniform(0.5, 2)), Scalar(logUniform(0.5, 2)), Scalar(logUniform(0.5, 2))};
    }
    return t;
  }

  /// Uniformly distributed rotation matrix: a normalised 4D Gaussian as a unit quaternion.
  Mat3<double> rotationMatrix() {
    std::normal_distribution<double> n;
    Quat<double> q(n(engine_), n(engine_), n(engine_), n(engine_));
    return glm::mat3_cast(glm::normalize(q));
  }

  /// Scale log-uniform in [0.1, 10].
  double logScale() { return std::pow(10.0, uniform(-1.0, 1.0)); }

  /// Unit upper-triangular shear with entries in [-0.5, 0.5].
  Mat3<double> shear() {
    Mat3<double> s(1.0);
    s[1][0] = uniform(-0.5, 0.5);
    s[2][0] = uniform(-0.5, 0.5);
    s[2][1] = uniform(-0.5, 0.5);
    return s;
  }

  /// A random forest of `n` nodes: each node's parent is a random earlier node (or none, p = 0.1).
  template <class Scalar> HierarchyT<Scalar> hierarchy(int n, bool uniformScales) {
    HierarchyT<Scalar> h;
    for (int i = 0; i < n; ++i) {
      NodeT<Scalar> node;
      node.name = "n" + std::to_string(i);
      node.parent = (i == 0 || chance(0.1)) ? kNoParent : integer(std::max(0, i - 4), i - 1);
      node.local = transform<Scalar>(uniformScales);
      h.add(node);
    }
    return h;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace skewlab::test
