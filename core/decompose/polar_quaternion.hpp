#pragma once
// quaternionPolar: the polar factor of a 3x3 X without iteration over matrices, as the dominant
// eigenvector of a 4x4 symmetric matrix built from X (Horn 1987; Higham & Noferini 2016). For
// float input it also makes polarDecompose's conditioning decision, exactly (see Phase 2). It does
// NOT build the rank-deficient factors (rank_deficient_polar.hpp) and does NOT iterate: when its
// acceptance test fails the caller falls back to scaled Newton.
#include "../conventions.hpp"

namespace skewlab {

/// What quaternionPolar concluded.
enum class QuaternionPolarOutcome {
  accepted,       // Q, S are the polar factors to the acceptance test's bound
  rankDeficient,  // rcond <= kSingularRcondEps eps (float input only): take the rank-deficient path
  rejected,       // the acceptance test failed, or a degenerate intermediate: use scaled Newton
};

/// The quaternion route's factors and the numbers its tests looked at.
template <class Scalar> struct QuaternionPolarResult {
  Mat3<Scalar> Q;        // orthogonal, det Q = sign det X (identity unless accepted)
  Mat3<Scalar> S;        // sym(Q^T X) (identity unless accepted)
  int rootSteps;         // Halley steps on the characteristic quartic
  double rcond;          // |det X| / (||X||_F ||cof X||_F), in double
  double skewResidual;   // ||skew(Q^T X)||_F / ||X||_F in double (= ||X - Q S||_F / ||X||_F before rounding)
  QuaternionPolarOutcome outcome;
};

/// Polar factor of X by the quaternion route, computed in double (for float input scalar double
/// arithmetic costs the same per operation; results are rounded once at the end).
/// Phase 1 (scale): float input as is (its squares and fourth powers cannot under- or overflow in
///   double); double input divided by a power of two so that its largest entry is in [0.5, 1).
///   Every formula below is homogeneous in X, so nothing is normalised by a division.
/// Phase 2 (invariants, conditioning): n = ||X||_F^2, C = cof X, c = ||C||_F^2, d = det X = x0 . C0,
///   rcond = |d| / sqrt(n c) (= 1 / (||X||_F ||X^-1||_F), polarDecompose's Phase 1 measure). For float
///   input the cofactors are 2x2 minors of floats, whose products are exact in double, so rcond and
///   the sign of d are those of the stored matrix to a few eps of double; when checkConditioning,
///   rcond <= kSingularRcondEps eps(float) gives outcome rankDeficient. For double input the
///   cofactors are as inexact as X's 2x2 minors: unless the cofactor trust test holds (||C||_F >=
///   2^-10 n and rcond >= 2^-10, decompose_rules.inl) the outcome is rejected (scaled Newton).
///   h = sign d; A = h X.
/// Phase 3 (Horn's matrix): tr(R(q)^T A) = q^T B q for unit q, with the 4x4 symmetric
///   B = [[tr A, a21-a12, a02-a20, a10-a01], [., a00-a11-a22, a01+a10, a02+a20],
///        [., ., a11-a00-a22, a12+a21], [., ., ., a22-a00-a11]]   (a_rc = A(row r, column c)).
///   Its eigenvalues are s1+s2+s3, s1-s2-s3, -s1+s2-s3, -s1-s2+s3 (s_i the singular values of X), so
///   the largest is lambda = s1+s2+s3, separated from the next by 2 (s2 + s3).
/// Phase 4 (largest root): lambda^2 = n + 2 e2 and e2^2 = c + 2 |d| lambda (e2 = s1 s2 + s1 s3 + s2 s3),
///   so lambda is the largest root of p(l) = l^4 - 2 n l^2 - 8 |d| l + n^2 - 4 c. Halley steps from
///   l0 = sqrt(n + 2 sqrt(c + 2 |d| sqrt(3 n))), an upper bound (lambda <= sqrt(3 n)), until a step is
///   <= 8 eps l (double) or <= 2^-13 l (float: the next error is ~(l / gap)^2 2^-39) (at most 8
///   steps; 2-4 in practice).
/// Phase 5 (eigenvector): adj(B - lambda I) = prod(gaps) q q^T; its diagonal is the four principal
///   3x3 minors, and the column with the largest diagonal entry is q (unnormalised). Q = h R(q) by
///   the homogeneous formula (divided by |q|^2), so Q is orthogonal to rounding.
/// Phase 6b (polish, double input): one linearised correction Q' = Q R(e), ((tr S) I - S) e =
///   2 axial(skew(Q^T X)) (the first-order condition for Q'^T X symmetric; the matrix has eigenvalues
///   s_i + s_j), which removes the adjugate's ~eps ||X|| / (s2 + s3) error as Newton's last step would.
/// Phase 6 (accept): S = sym(Q^T X); accepted when ||skew(Q^T X)||_F <= 64 eps(double) ||X||_F for
///   double input, <= eps(float) ||X||_F for float input.
/// Preconditions: X finite; for double input (or checkConditioning = false) the caller has made
///   the conditioning decision. Degenerate input: X == 0 gives rankDeficient (float, checking) or
///   rejected; Q = S = I unless accepted.
/// See also polarDecompose (PolarMethod::quaternion), rankDeficientPolar.
template <class Scalar>
QuaternionPolarResult<Scalar> quaternionPolar(const Mat3<Scalar>& x, bool checkConditioning = false);

}  // namespace skewlab
