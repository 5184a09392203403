#pragma once
// Shared helpers of the test_decompose_*.cpp suites: fixed matrices and an independent reference
// polar factor (in double-double, never through core/decompose). The random source,
// eps, Frobenius norm and finiteness test are tests/support/test_support.hpp's.
#include "double_double.hpp"
#include "test_support.hpp"

#include "conventions.hpp"
#include "decompose/affine.hpp"
#include "decompose/batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace skewlab::test {

// affineDecompose with the batch kernels' methods (batch.hpp), which the batch and the decompose
// policy must reproduce; the per-call defaults (quaternion, direct) are another algorithm.
inline AffineOptions batchMethods() {
  AffineOptions o;
  o.polar.method = kBatchPolarMethod;
  o.spectral.method = kBatchSpectralMethod;
  return o;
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

}  // namespace skewlab::test

namespace skewlab::test {

/// Reference polar factor in double-double (~106 bits, the same in every build: double_double.hpp):
/// scaled Newton Q <- (g Q + Q^-T / g) / 2 with a fixed generous iteration count, Q^-T from the
/// cofactors over the determinant; written independently of core/decompose/polar.cpp.
template <class Scalar> Mat3<double> referencePolarFactor(const Mat3<Scalar>& x) {
  using DD = DoubleDouble;
  DD q[3][3];
  // The polar factor of c X is that of X: normalise by a power of two (exact) so that the inverse of
  // a subnormal X, and the norms below, cannot overflow.
  double big = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) big = std::max(big, std::abs(static_cast<double>(x[c][r])));
  // In two halves: 2^1074 for a subnormal X is not a double, 2^537 twice is.
  const int e = big > 0 && std::isfinite(big) ? -std::ilogb(big) : 0;
  const double half1 = std::ldexp(1.0, e / 2), half2 = std::ldexp(1.0, e - e / 2);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) q[c][r] = DD(static_cast<double>(x[c][r]) * half1 * half2);
  for (int i = 0; i < 60; ++i) {
    // cof[c][r] = the cofactor of entry (c, r); Q^-T = cof / det (column-major like glm: q[column][row]).
    DD cof[3][3];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        const int c1 = (c + 1) % 3, c2 = (c + 2) % 3, r1 = (r + 1) % 3, r2 = (r + 2) % 3;
        cof[c][r] = q[c1][r1] * q[c2][r2] - q[c1][r2] * q[c2][r1];
      }
    const DD det = q[0][0] * cof[0][0] + q[0][1] * cof[0][1] + q[0][2] * cof[0][2];
    double nq = 0, ninv = 0;
    DD invT[3][3];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        invT[c][r] = cof[c][r] / det;
        nq += static_cast<double>(q[c][r]) * static_cast<double>(q[c][r]);
        ninv += static_cast<double>(invT[c][r]) * static_cast<double>(invT[c][r]);
      }
    // Any g > 0 converges; the scaling (in double, exact enough for a step size) only speeds it up.
    const double g = i < 8 ? std::sqrt(std::sqrt(ninv / nq)) : 1.0;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) q[c][r] = (q[c][r] * DD(g) + invT[c][r] / DD(g)) * DD(0.5);
  }
  Mat3<double> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = static_cast<double>(q[c][r]);
  return out;
}

}  // namespace skewlab::test
