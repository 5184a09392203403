#pragma once
// factorTranslation: splits an affine 4x4 matrix into its translation and its linear part.
// It does NOT check that the last row is (0, 0, 0, 1); a projective matrix is the caller's problem.
#include "../conventions.hpp"

namespace skewlab {

/// The two factors of M = T X.
template <class Scalar> struct TranslationFactors {
  Vec3<Scalar> t;  // the last column of M, rows 0..2 (flat indices 12..14)
  Mat4<Scalar> T;  // identity with t in the last column
  Mat3<Scalar> X;  // the upper-left 3x3 of M (as a 4x4 it is M with its translation zeroed)
};

/// Factors an affine matrix into a translation and a linear map.
///   M = T X,  T = [I t; 0 1],  X = [L 0; 0 1],  L = upper-left 3x3 of M.
/// Precondition: M's last row is (0, 0, 0, 1); otherwise T X != M (the projective row is dropped).
/// Degenerate input: none; NaN or infinite entries are copied through unchanged.
/// See also affineDecompose, linearPart, translationPart (transform.hpp).
template <class Scalar> TranslationFactors<Scalar> factorTranslation(const Mat4<Scalar>& m);

}  // namespace skewlab
