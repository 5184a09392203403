#pragma once
// Small numerical helpers shared by the core/decompose units: finiteness tests, overflow-safe
// Frobenius norms, exact power-of-two rescaling, cofactors and a pivoted 3x3 inverse.
// It does NOT try to be a general linear-algebra library; everything here is 3x3 and inline.
#include "../../conventions.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <limits>

namespace skewlab::detail {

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

/// 2^e as a constant expression, for |e| small enough that 2^e is a normal number.
template <class Scalar> constexpr Scalar exactPow2(int e) {
  Scalar p(1);
  for (; e > 0; --e) p *= Scalar(2);
  for (; e < 0; ++e) p /= Scalar(2);
  return p;
}

/// m * 2^exponent. Exact (barring under/overflow), so rescaling never adds error. When 2^exponent
/// is itself a normal number (|exponent| <= max_exponent - 2, e.g. |e| <= 126 in float) it is one
/// multiplication per entry by that exact power of two (identical results: a product by 2^e is
/// exact whenever ldexp's is); otherwise entry-wise ldexp, which also reaches exponents whose power
/// of two is not representable.
template <class Scalar> Mat3<Scalar> scaledByPow2(const Mat3<Scalar>& m, int exponent) {
  constexpr int kDirect = std::numeric_limits<Scalar>::max_exponent - 2;
  if (exponent >= -kDirect && exponent <= kDirect) return m * std::ldexp(Scalar(1), exponent);
  Mat3<Scalar> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = std::ldexp(m[c][r], exponent);
  return out;
}

/// The range of largest entries for which 3x3 products, squares and cofactors need no rescaling:
/// [2^(min_exponent / 8), 2^(max_exponent / 8)], i.e. [2^-15, 2^16] in float, [2^-127, 2^128] in
/// double. Squares of entries there stay within [2^-30, 2^32] (float) and cubes within [2^-45, 2^48],
/// far from under/overflow (2^-126 .. 2^128), so rescaling by a power of two would change nothing.
template <class Scalar> bool inUnscaledRange(Scalar big) {
  constexpr Scalar low = exactPow2<Scalar>(std::numeric_limits<Scalar>::min_exponent / 8);
  constexpr Scalar high = exactPow2<Scalar>(std::numeric_limits<Scalar>::max_exponent / 8);
  return big >= low && big <= high;
}

/// Sum of m_ij^2, unguarded (it may under/overflow; frobeniusNorm guards it).
/// Summed column by column, then across: three independent chains instead of one of nine adds.
template <class Scalar> Scalar sumOfSquares(const Mat3<Scalar>& m) {
  return (glm::dot(m[0], m[0]) + glm::dot(m[1], m[1])) + glm::dot(m[2], m[2]);
}

/// Frobenius norm of m computed on m * 2^-e (largest entry in [0.5, 1)), so that entries near 1e30
/// in float (whose squares overflow) or near 1e-30 (whose squares underflow) still give a norm.
template <class Scalar> Scalar frobeniusNormRescaled(const Mat3<Scalar>& m) {
  const Scalar big = maxAbs(m);
  if (!(big > Scalar(0)) || !std::isfinite(big)) return big;
  const int e = binaryExponent(big);
  return std::ldexp(std::sqrt(sumOfSquares(scaledByPow2(m, -e))), e);
}

/// Frobenius norm sqrt(sum m_ij^2), overflow- and underflow-safe.
/// Fast path: the plain sum of squares, whenever it is finite and at least 16 min_normal / eps.
/// Then no square overflowed, and the squares that fell below min_normal (each off by at most
/// min_normal, at most 9 of them) change the sum by <= 9 min_normal < eps / 16 of it relatively,
/// far below the rounding of the sum itself. Otherwise (a NaN, an overflowing or a tiny sum) it
/// falls back to frobeniusNormRescaled, which gives the same value up to the last bit.
template <class Scalar> Scalar frobeniusNorm(const Mat3<Scalar>& m) {
  constexpr Scalar kSmallestDirect =
      Scalar(16) * std::numeric_limits<Scalar>::min() / std::numeric_limits<Scalar>::epsilon();
  const Scalar sum = sumOfSquares(m);
  if (sum >= kSmallestDirect && sum <= std::numeric_limits<Scalar>::max()) return std::sqrt(sum);
  return frobeniusNormRescaled(m);
}

/// The cofactor matrix cof(m) = det(m) m^-T, column by column: (m1 x m2, m2 x m0, m0 x m1) for the
/// columns m0, m1, m2 of m; det(m) = m0 . (m1 x m2). Unguarded: callers keep m's entries in a
/// range where products of three entries neither under- nor overflow.
template <class Scalar> Mat3<Scalar> cofactorMatrix(const Mat3<Scalar>& m) {
  return Mat3<Scalar>(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

/// Inverse of m by Gaussian elimination with partial pivoting (row interchanges), for a matrix
/// already normalised by a power of two (largest entry in [0.5, 1), as scaledByPow2 by
/// -binaryExponent(maxAbs(m)) leaves it). Unlike the adjugate, whose 2x2
/// cofactors cancel catastrophically for a nearly rank-1 m (error ~ eps ||m||^3 rather than
/// eps ||m|| ||adj m||), elimination is backward stable: the computed inverse and the sign of the
/// determinant are those of a matrix within a few eps ||m|| of m. Used for the conditioning test and
/// the first Newton step, where the hand of the polar factor is decided.
/// Returns false if a pivot is 0 or the result is not finite.
template <class Scalar> bool tryInversePivoted(const Mat3<Scalar>& m, Mat3<Scalar>& inverse) {
  // a[r][c] row-major working copy of m (glm stores m[c][r]); b starts as I and becomes m^-1.
  Scalar a[3][3], b[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      a[r][c] = m[c][r];
      b[r][c] = r == c ? Scalar(1) : Scalar(0);
    }
  for (int k = 0; k < 3; ++k) {
    int pivot = k;
    for (int r = k + 1; r < 3; ++r)
      if (std::abs(a[r][k]) > std::abs(a[pivot][k])) pivot = r;
    if (!(a[pivot][k] != Scalar(0))) return false;
    if (pivot != k)
      for (int c = 0; c < 3; ++c) {
        std::swap(a[k][c], a[pivot][c]);
        std::swap(b[k][c], b[pivot][c]);
      }
    for (int r = k + 1; r < 3; ++r) {
      const Scalar factor = a[r][k] / a[k][k];
      for (int c = k; c < 3; ++c) a[r][c] -= factor * a[k][c];
      for (int c = 0; c < 3; ++c) b[r][c] -= factor * b[k][c];
    }
  }
  for (int k = 2; k >= 0; --k) {  // back substitution, all right-hand sides at once
    for (int c = 0; c < 3; ++c) {
      Scalar v = b[k][c];
      for (int j = k + 1; j < 3; ++j) v -= a[k][j] * b[j][c];
      b[k][c] = v / a[k][k];
    }
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) inverse[c][r] = b[r][c];
  return allFinite(inverse);
}

/// The power-of-two exponent by which the non-iterative solvers (polar_quaternion.cpp,
/// spectral_direct.cpp), which work in double, divide their input first: 0 for float (products of
/// up to four float entries neither under- nor overflow in double), else the largest entry's binary
/// exponent, so that those products stay in range for double input too.
template <class Scalar> int doubleWorkExponent(const Mat3<Scalar>& m) {
  if constexpr (std::is_same_v<Scalar, float>) {
    (void)m;
    return 0;
  } else {
    return binaryExponent(maxAbs(m));
  }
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

}  // namespace skewlab::detail
