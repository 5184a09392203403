#pragma once
// Shared helpers of the test_decompose_*.cpp suites: seeded random matrices and independent
// reference computations (in double, through glm only, never through core/decompose).
#include "conventions.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace skewlab::test {

template <class Scalar> constexpr Scalar kEps = std::numeric_limits<Scalar>::epsilon();

/// Frobenius norm in double of any 3x3.
template <class Scalar> double frob(const Mat3<Scalar>& m) {
  double s = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s += double(m[c][r]) * double(m[c][r]);
  return std::sqrt(s);
}

template <class Scalar> double frob(const Mat4<Scalar>& m) {
  double s = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s += double(m[c][r]) * double(m[c][r]);
  return std::sqrt(s);
}

template <class Scalar> bool finite(const Mat3<Scalar>& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

template <class Scalar> bool finite(const Vec3<Scalar>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline Mat3<double> rotZ(double rad) {
  Mat3<double> r(1.0);
  r[0][0] = std::cos(rad);
  r[0][1] = std::sin(rad);
  r[1][0] = -std::sin(rad);
  r[1][1] = std::cos(rad);
  return r;
}

inline Mat3<double> rotX(double rad) {
  Mat3<double> r(1.0);
  r[1][1] = std::cos(rad);
  r[1][2] = std::sin(rad);
  r[2][1] = -std::sin(rad);
  r[2][2] = std::cos(rad);
  return r;
}

inline Mat3<double> diag3(double a, double b, double c) {
  Mat3<double> d(1.0);
  d[0][0] = a;
  d[1][1] = b;
  d[2][2] = c;
  return d;
}

/// Rotation angle by acos of the trace (a different formula from the library's atan2 one).
inline double angleByTrace(const Mat3<double>& r) {
  const double c = (r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0;
  return std::acos(std::fmax(-1.0, std::fmin(1.0, c)));
}

/// Deterministic random source for the property tests.
class RandomMatrices {
 public:
  explicit RandomMatrices(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  /// Uniformly distributed rotation: a normalised 4D Gaussian as a unit quaternion.
  Mat3<double> rotation() {
    std::normal_distribution<double> n;
    Quat<double> q(n(rng_), n(rng_), n(rng_), n(rng_));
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

 private:
  std::mt19937_64 rng_;
};

}  // namespace skewlab::test

namespace skewlab::test {

/// Reference polar factor in long double (x86-64: 64-bit mantissa, eps ~ 1e-19): scaled Newton with
/// a fixed generous iteration count; written independently of core/decompose/polar.cpp.
template <class Scalar> Mat3<double> referencePolarFactor(const Mat3<Scalar>& x) {
  using LD = long double;
  Mat3<LD> q(x);
  // The polar factor of c X is that of X: normalise by a power of two (exact) so that the inverse of
  // a subnormal X, and the double norms below, cannot overflow.
  LD big = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) big = std::max(big, std::abs(q[c][r]));
  if (big > 0 && std::isfinite(big)) q = q * std::ldexp(LD(1), -std::ilogb(big));
  for (int i = 0; i < 60; ++i) {
    const Mat3<LD> inv = glm::inverse(q);
    LD g = 1;
    if (i < 8) g = std::sqrt(LD(frob(inv)) / LD(frob(q)));
    q = (q * g + glm::transpose(inv) / g) * LD(0.5);
  }
  return Mat3<double>(q);
}

}  // namespace skewlab::test
