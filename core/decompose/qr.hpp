#pragma once
// qrDecompose: A = Q R for a 3x3 matrix by modified Gram-Schmidt, the building block of the QR
// eigenvalue iteration in spectral.hpp. It does NOT pivot columns and does NOT use Householder
// reflections (for 3x3 the cross-product fallback below is enough to keep Q orthonormal).
#include "../conventions.hpp"

namespace skewlab {

/// The two factors of A = Q R.
template <class Scalar> struct QrResult {
  Mat3<Scalar> Q;  // orthonormal columns, det Q = +1
  Mat3<Scalar> R;  // Q^T A with its (rounding-level) strictly lower part set to 0
};

/// QR factorisation of a 3x3 matrix by modified Gram-Schmidt.
///   q0 = a0 / |a0|,  q1 = normalise(a1 - (q0.a1) q0)  (re-orthogonalised once: "twice is enough"),
///   q2 = q0 x q1,    R = Q^T A  (upper triangular).
/// The third column comes from the cross product, not from a2, so det Q = +1 always and r22 carries
/// the sign of det A (r22 < 0 when det A < 0). Diagonal entries r00, r11 are >= 0.
/// Preconditions: none. Degenerate input: a column whose remaining part is <= 16 eps times its own
/// length (or the whole matrix's norm) is treated as dependent and replaced by a unit vector
/// perpendicular to the previous q's (cross-product fallback), so Q stays orthonormal and R upper
/// triangular with a ~0 on the diagonal. A == 0 or non-finite A gives Q = I, R = Q^T A.
/// See also spectralDecompose (SpectralMethod::qr).
template <class Scalar> QrResult<Scalar> qrDecompose(const Mat3<Scalar>& a);

}  // namespace skewlab
