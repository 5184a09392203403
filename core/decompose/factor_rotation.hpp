#pragma once
// factorRotation: splits an orthogonal matrix Q into a sign f = +-1 and a proper rotation R.
// It does NOT orthonormalise Q; feed it the orthogonal polar factor.
#include "../conventions.hpp"

namespace skewlab {

/// The two factors of Q = F R with F = f I.
template <class Scalar> struct RotationFactors {
  Scalar f;        // +1 or -1: the sign of det(Q)
  Mat3<Scalar> R;  // f Q, a rotation (det +1) when Q is orthogonal
};

/// Factors an orthogonal matrix into a sign and a rotation.
///   f = sign(det Q),  R = f Q,  so Q = (f I) R and det R = f^3 det Q = |det Q| = +1.
/// f is taken from det(Q) itself, never from a determinant of the matrix Q came from: the classic
/// decomp_affine reuses det(X) from the polar step, which is 0 for singular X even though the
/// completed Q may be a reflection; testing Q directly gives the right hand in every case.
/// Precondition: Q orthogonal (det Q = +-1). Degenerate input: det Q == 0 or NaN gives f = +1, R = Q.
/// See also polarDecompose, affineDecompose.
template <class Scalar> RotationFactors<Scalar> factorRotation(const Mat3<Scalar>& q);

}  // namespace skewlab
