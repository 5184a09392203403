#pragma once
// rankDeficientPolar: Phase 3 of polarDecompose, the construction used when X is numerically
// rank-deficient (or its hand is not determined), and the one-sided Jacobi SVD it is built on.
// Its sweep cap and stopping tolerance are kOneSidedJacobiMaxSweeps and kOneSidedJacobiTolEps
// (tolerances.hpp).
// Internal to core/decompose; callers use polarDecompose. It does NOT test whether X is
// rank-deficient: polarDecompose decides that.
#include "../polar.hpp"
#include "tolerances.hpp"

namespace skewlab::detail {

/// X V = W with V orthogonal and W's columns mutually orthogonal: the SVD X = U diag(sigma) V^T with
/// u_i = w_i / sigma_i, by one-sided (Hestenes) Jacobi.
template <class Scalar> struct OneSidedJacobiSvd {
  Mat3<Scalar> V;      // the accumulated rotations, columns permuted by the sort: det V = +-1
  Mat3<Scalar> W;      // X V, columns sorted by norm, descending
  Vec3<Scalar> sigma;  // sigma_i = |w_i|: the singular values, descending
  int sweeps;          // sweeps performed, <= kOneSidedJacobiMaxSweeps
  bool converged;      // a whole sweep found every pair orthogonal (see kOneSidedJacobiTolEps)
};

/// One-sided Jacobi SVD of a 3x3 (Hestenes 1958, "Inversion of matrices by biorthogonalization";
/// accuracy: Demmel & Veselic 1992, "Jacobi's method is more accurate than QR").
/// Phase 1 (sweeps): A = X, V = I; for each pair (p, q) in cyclic order (0,1), (0,2), (1,2) with
///   alpha = |a_p|^2, beta = |a_q|^2, gamma = a_p . a_q and |gamma| > 8 eps sqrt(alpha) sqrt(beta):
///   zeta = (beta - alpha) / (2 gamma), t = sign(zeta) / (|zeta| + sqrt(1 + zeta^2)) (the smaller root,
///   so the rotation is at most 45 degrees; t = 1 / (2 zeta) once |zeta| >= 1/eps, where 1 + zeta^2
///   rounds to zeta^2 so the two agree, and zeta^2 could overflow), c = 1 / sqrt(1 + t^2), s = c t, and
///   [a_p a_q] <- [a_p a_q] [c s; -s c], the same for [v_p v_q]. This makes a_p . a_q = 0. Stops after a
///   sweep with no rotation, or after kOneSidedJacobiMaxSweeps.
/// Phase 2 (sort): sigma_i = |a_i|, columns of A and V permuted together so sigma is descending.
/// X^T X is never formed, so the condition number is not squared: each rotation is backward stable
/// for the two columns it touches, W = (X + E) V with ||E||_F <= O(eps) ||X||_F, and the singular values
/// are accurate to O(eps) sigma_1 (and relatively, for X = B D with B well conditioned).
/// Float input is rotated in double (the stopping test stays 8 eps of float) and rounded at the end,
///   so that the squares of its tiny columns, down to float's subnormals, neither underflow nor
///   lose their precision: a rank-1 float X with s_2 ~ 1e-20 converges like any other.
/// Preconditions: x finite and power-of-two normalised (largest |x_ij| in [0.5, 1)), so that squared
///   column norms neither overflow nor, for the columns that matter, underflow.
/// Degenerate input: a zero column gets sigma = 0 and is never rotated; X == 0 gives V = I, W = 0.
/// See also rankDeficientPolar, spectralDecompose (two-sided Jacobi on a symmetric matrix).
template <class Scalar> OneSidedJacobiSvd<Scalar> oneSidedJacobiSvd(const Mat3<Scalar>& x);

/// Q S = X with Q orthogonal and S symmetric PSD, for any finite X that polarDecompose sends here
/// (see polar.hpp, Phase 3): the SVD above on the power-of-two-normalised X; u_1 = w_1 / sigma_1;
/// u_2 = w_2 / |w_2| (w_2 re-orthogonalised against u_1) if sigma_2 > 8 eps sigma_1, else any unit
/// vector perpendicular to u_1; u_3 = +-u_1 x u_2, on the side of w_3 if sigma_3 > 8 eps sigma_1
/// (then det Q = sign det X), else with the sign of det V so that det Q = +1 (a numerically
/// rank-deficient X has no hand: the unmirrored choice); Q = U V^T, S = sym(Q^T X).
///   status singular, converged true, iterations 0. X == 0 gives Q = I, S = 0.
/// Accuracy: Q S - X = Q skew(Q^T X), whose entries are the dropped sigma_i (each <= 8 eps sigma_1),
///   the columns' residual non-orthogonality (<= 8 eps) and the rotations' rounding: O(eps) ||X||_F
///   whatever the spread of the singular values. S's eigenvalues are sigma_1, sigma_2, sigma_3 up to
///   O(eps) sigma_1, the dropped ones possibly negative (at worst -8 eps sigma_1 each).
/// Preconditions: X finite (polarDecompose checks it first).
/// Degenerate input: X whose third singular value is above the threshold (affineDecompose's recovery
///   from an indefinite Newton stretch, or rcond just below 8 eps) keeps its hand: det Q may be -1.
/// See also polarDecompose, oneSidedJacobiSvd.
template <class Scalar> PolarResult<Scalar> rankDeficientPolar(const Mat3<Scalar>& x);

}  // namespace skewlab::detail
