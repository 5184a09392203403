#pragma once
// Small numerical helpers shared by the core/decompose units: finiteness tests, overflow-safe
// Frobenius norms, exact power-of-two rescaling and a guarded 3x3 inverse.
// It does NOT try to be a general linear-algebra library; everything here is 3x3 and inline.
#include "../conventions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skewlab::decompose_detail {

template <class Scalar> bool allFinite(const Mat3<Scalar>& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

template <class Scalar> bool allFinite(const Mat4<Scalar>& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

template <class Scalar> bool allFinite(const Vec3<Scalar>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Largest |m_ij|.
template <class Scalar> Scalar maxAbs(const Mat3<Scalar>& m) {
  Scalar best(0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) best = std::max(best, std::abs(m[c][r]));
  return best;
}

/// The binary exponent e with 2^(e-1) <= x < 2^e (0 for x == 0).
template <class Scalar> int binaryExponent(Scalar x) {
  int e = 0;
  (void)std::frexp(x, &e);
  return e;
}

/// m * 2^exponent, entry by entry. Exact (barring under/overflow), so rescaling never adds error;
/// ldexp also reaches exponents whose power of two itself would not be representable.
template <class Scalar> Mat3<Scalar> scaledByPow2(const Mat3<Scalar>& m, int exponent) {
  Mat3<Scalar> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = std::ldexp(m[c][r], exponent);
  return out;
}

/// Frobenius norm sqrt(sum m_ij^2), computed on the rescaled matrix so that entries near 1e30 in
/// float (whose squares overflow) or near 1e-30 (whose squares underflow) still give a norm.
template <class Scalar> Scalar frobeniusNorm(const Mat3<Scalar>& m) {
  const Scalar big = maxAbs(m);
  if (!(big > Scalar(0)) || !std::isfinite(big)) return big;
  const int e = binaryExponent(big);
  Scalar sum(0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const Scalar v = std::ldexp(m[c][r], -e);
      sum += v * v;
    }
  return std::ldexp(std::sqrt(sum), e);
}

/// Inverse of m through the adjugate, computed on the power-of-two-normalised matrix so that the
/// determinant neither under- nor overflows for any finite well-conditioned m.
/// Returns false (and leaves `inverse` unspecified) if the determinant is 0 or the result is not finite.
template <class Scalar> bool tryInverse(const Mat3<Scalar>& m, Mat3<Scalar>& inverse) {
  const Scalar big = maxAbs(m);
  if (!(big > Scalar(0)) || !std::isfinite(big)) return false;
  const int e = binaryExponent(big);
  const Mat3<Scalar> normalised = scaledByPow2(m, -e);
  const Scalar det = glm::determinant(normalised);
  if (!(det != Scalar(0)) || !std::isfinite(det)) return false;
  inverse = scaledByPow2(glm::inverse(normalised), -e);  // (2^e N)^-1 = 2^-e N^-1
  return allFinite(inverse);
}

/// (m + m^T) / 2.
template <class Scalar> Mat3<Scalar> symmetricPart(const Mat3<Scalar>& m) {
  return (m + glm::transpose(m)) * Scalar(0.5);
}

template <class Scalar> Mat3<Scalar> identity3() { return Mat3<Scalar>(Scalar(1)); }

/// A unit vector perpendicular to the unit vector v: crossed with the coordinate axis least
/// aligned with v, so the cross product is never short.
template <class Scalar> Vec3<Scalar> anyPerpendicular(const Vec3<Scalar>& v) {
  const Vec3<Scalar> a = glm::abs(v);
  Vec3<Scalar> axis(Scalar(0));
  if (a.x <= a.y && a.x <= a.z)
    axis.x = Scalar(1);
  else if (a.y <= a.z)
    axis.y = Scalar(1);
  else
    axis.z = Scalar(1);
  return glm::normalize(glm::cross(v, axis));
}

}  // namespace skewlab::decompose_detail
