#pragma once
// qrDecompose: A = Q R for a 3x3 matrix by three Givens rotations, the building block of the QR
// eigenvalue iteration in spectral.hpp. It does NOT pivot columns and does NOT use Householder
// reflections (three rotations are the whole job for 3x3 and keep det Q = +1).
// Givens QR is backward stable with no tolerance at all: no "dependent column" test decides
// anything, so a graded A (columns of size 1 and ~eps) loses nothing below the diagonal.
#include "../../conventions.hpp"

namespace skewlab {

/// The two factors of A = Q R.
template <class Scalar> struct QrResult {
  Mat3<Scalar> Q;  // orthonormal columns, det Q = +1
  Mat3<Scalar> R;  // upper triangular, strictly lower part exactly 0
};

/// QR factorisation of a 3x3 matrix by Givens rotations.
///   R = G(1,2) G(0,1) G(0,2) A  (each G zeroes one entry below the diagonal),  Q = (G(1,2) G(0,1) G(0,2))^T.
/// Q is a product of rotations, so det Q = +1 always; r00 = |a0| >= 0 and r11 >= 0, so r22 carries the
/// sign of det A (r22 < 0 when det A < 0). R's strictly lower part is exactly 0.
/// Backward stable: A + E = Q R with ||E||_F <= ~6 eps ||A||_F (Golub & Van Loan 5.1.10), whatever
/// the spread of A's columns.
/// Preconditions: none. Degenerate input: a column already 0 below the diagonal needs no rotation
/// (A == 0 gives Q = I, R = 0); a rank-deficient A gives a 0 on R's diagonal. Non-finite entries
/// make the affected rotations non-finite (the QR iteration's callers check finiteness).
/// See also spectralDecompose (SpectralMethod::qr).
template <class Scalar> QrResult<Scalar> qrDecompose(const Mat3<Scalar>& a);

}  // namespace skewlab
