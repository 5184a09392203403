#pragma once
// directEigen: the eigen-decomposition of a symmetric 3x3 matrix without iteration: eigenvalues
// from the characteristic cubic in trigonometric form, one eigenvector from cross products, the
// other two from an exact 2x2 rotation in its orthogonal complement. It does NOT sort or snuggle
// (snuggle.hpp) and does NOT iterate: when its accuracy test fails, spectralDecompose falls back to
// Jacobi.
#include "../conventions.hpp"

namespace skewlab {

/// The direct solver's factors and the number its acceptance test looked at.
template <class Scalar> struct DirectEigenResult {
  Mat3<Scalar> U;          // columns are unit eigenvectors, det U = +1
  Vec3<Scalar> k;          // k[i] belongs to U[i]; unsorted
  double offDiagonal;      // ||offdiag(U^T S U)||_F / ||S||_F, computed in double (see Phase 5)
  bool accepted;           // offDiagonal within Phase 5's bound and all finite
};

/// Eigen-decomposition of S = S^T (only (S + S^T)/2 is used), computed in double for float input.
/// Phase 1 (scale, shift): float input as is, double input divided by a power of two (largest
///   entry in [0.5, 1)); m = tr S' / 3, K = S' - m I, h = ||K||_F^2 / 2. If h == 0, S = m I (U = I).
/// Phase 2 (the isolated eigenvalue; Smith 1961, "Eigenvalues of a symmetric 3 x 3 matrix", CACM 4,
///   for the shifted form; Eberly 2014, "A Robust Eigensolver for 3 x 3 Symmetric Matrices", for
///   which root is isolated): K's characteristic polynomial is mu^3 - h mu - det K. For det K >= 0
///   its largest root, in [sqrt h, sqrt(4 h / 3)], is farther from the middle root than the smallest
///   is (otherwise the smallest, by symmetry); that simple root (f' >= 2 h there) is found by Halley
///   steps from the upper bound (2-4 steps to double precision, at most 8), instead of the
///   trigonometric form's acos and cos.
/// Phase 3 (its eigenvector v): the longest cross product of two rows of S' - lambda I; every row is
///   perpendicular to v, so the longer of those two rows, normalised, is a.
/// Phase 4 (the other two): with (a, b = v x a) an orthonormal basis of v's complement, the 2x2 matrix
///   [a b]^T S' [a b] is diagonalised by one exact Jacobi rotation (Golub & Van Loan 8.5.1), so the
///   three columns are orthonormal by construction even when two eigenvalues coincide.
/// Phase 5 (accept): k = Rayleigh quotients (v^T S' v and the rotated 2x2 diagonal) times 2^e; the
///   off-diagonal of U^T S' U is v's coupling to the plane, (v^T S' a, v^T S' b), and the rotated
///   block's residual; accepted when its norm is <= 32 eps(double) ||S'||_F (double input) or
///   <= eps(float) ||S'||_F (float input).
/// Preconditions: none. Degenerate input: non-finite S gives accepted = false with U = I, k = 0;
///   S = 0 gives U = I, k = 0, accepted. Repeated eigenvalues are fine (any basis of the eigenspace).
/// See also spectralDecompose (SpectralMethod::direct), snuggle.
template <class Scalar> DirectEigenResult<Scalar> directEigen(const Mat3<Scalar>& s);

}  // namespace skewlab
