#pragma once
// affineDecompose: the full Shoemake-Duff factorisation M = T F R U K U^T of an affine 4x4 matrix,
// its recomposition, and the shear-free rebuild T R diag(f k) used by the "decompose" policies.
// It does NOT handle projective matrices (last row != (0,0,0,1)): that row is ignored, and the CLI
// rejects such input before it gets here.
#include "factor_rotation.hpp"
#include "factor_translation.hpp"
#include "polar.hpp"
#include "snuggle.hpp"
#include "spectral.hpp"
#include "status.hpp"

#include <array>
#include <optional>

namespace skewlab {

struct AffineOptions {
  PolarOptions polar;
  SpectralOptions spectral;
  /// Rotation the stretch frame U is snuggled towards; nullopt = identity (Shoemake's snuggle).
  /// Pass the previous frame's U for the frame-to-frame variant.
  std::optional<Mat3<double>> snuggleReference;
  /// Fill AffineDecomposition::residuals: 7 more 3x3 products (4 for F R U K U^T, R^T R, U^T U,
  /// Q^T X) and 5 Frobenius norms. Off (the default, as the hierarchy policies and the batch run):
  /// they are NaN.
  bool computeResiduals = false;
  /// Fill snuggleCandidateAnglesRad with all 24 angles (24 atan2). Off (the default): they are NaN
  /// (snuggleIndex and snuggleAngleRad are always filled).
  bool candidateAngles = false;
};

/// `options` with the diagnostics on: residuals and all 24 candidate angles, what a caller that shows
/// them asks for (the CLI's decompose, the Snuggle lesson's table). The factors, iteration counts and
/// snuggle choice are the same as without them.
inline AffineOptions withDiagnostics(AffineOptions options = {}) {
  options.computeResiduals = true;
  options.candidateAngles = true;
  return options;
}

/// Every factor of M = T F R U K U^T, plus diagnostics.
template <class Scalar> struct AffineDecomposition {
  DecomposeStatus status;  // not_finite > singular > not_converged > ok
  Vec3<Scalar> t;          // translation
  Mat4<Scalar> T;          // translation matrix
  Mat3<Scalar> X;          // linear part, X = Q S
  Mat3<Scalar> Q;          // orthogonal polar factor, Q = F R
  Mat3<Scalar> S;          // symmetric PSD stretch, S = U K U^T
  Scalar f;                // sign of det Q: +1, or -1 for a mirror
  Mat3<Scalar> F;          // f I
  Mat3<Scalar> R;          // rotation (det +1)
  Mat3<Scalar> U;          // stretch rotation (det +1), after snuggle
  Vec3<Scalar> k;          // stretch factors (>= 0), permuted like U's columns
  Mat3<Scalar> K;          // diag(k)
  Mat3<Scalar> Ut;         // U^T
  int polarIterations;
  bool polarConverged;
  int spectralIterations;  // Jacobi sweeps or QR steps (0 for the direct solver)
  PolarMethod polarMethodUsed = PolarMethod::scaled;        // see PolarResult::methodUsed
  SpectralMethod spectralMethodUsed = SpectralMethod::jacobi;  // see SpectralResult::methodUsed
  int snuggleIndex;        // 0..23, see snuggleCandidate
  Scalar snuggleAngleRad;  // angle of reference^T U
  std::array<Scalar, kSnuggleCandidateCount> snuggleCandidateAnglesRad;  // NaN unless options.candidateAngles
  struct {                  // all NaN unless options.computeResiduals
    Scalar reconstruction;  // ||X - F R U K U^T||_F / ||X||_F (0 when X == 0)
    Scalar orthogonality;   // max(||R^T R - I||_F, ||U^T U - I||_F)
    Scalar symmetry;        // ||Q^T X - X^T Q||_F / (2 ||X||_F): how far Q is from the true polar factor
  } residuals;
};

/// Decomposes an affine matrix into translation, sign, rotation and stretch.
///   M = T X,  X = Q S (polar),  Q = F R (sign),  S = U K U^T (spectral),  U, k snuggled:
///   M = T F R U K U^T.
/// Phases: factorTranslation; polarDecompose (Higham's scaled Newton by default; Shoemake & Duff 1992
///   "Matrix animation and polar decomposition"); factorRotation with f from det Q itself;
///   spectralDecompose (cyclic Jacobi by default); snuggle towards options.snuggleReference or I
///   (Shoemake, Graphics Gems IV). Wrong-hand recovery: when Newton converged (status ok) but a
///   stretch factor is below -64 eps ||X||_F, det X was below its own rounding error and Newton took
///   the wrong hand; Q is then rebuilt by the rank-deficient path (status singular) and S re-split.
/// Preconditions: M's last row is (0, 0, 0, 1) (not checked; the caller's problem, see file header).
/// Degenerate input: any NaN/Inf gives status not_finite with t = 0 and identity factors (k = 1);
///   a numerically rank-deficient linear part gives status singular with finite factors
///   (R, U rotations; k >= 0 with zeros; still M = T F R U K U^T); an iteration cap gives
///   not_converged. An ok result never contains a NaN in a field it was asked to compute (a
///   non-finite intermediate from finite input, e.g. an overflowing capped Newton iterate, demotes
///   it to not_converged with identity factors); the fields switched
///   off by options.computeResiduals / options.candidateAngles are NaN.
/// See also recompose, recomposeShearFree, toShoemake.
template <class Scalar> AffineDecomposition<Scalar> affineDecompose(const Mat4<Scalar>& m, const AffineOptions& options = {});

/// The text's / Graphics Gems IV AffineParts: t, q (rotation), u (stretch rotation), k, f.
template <class Scalar> struct ShoemakeParts {
  Vec3<Scalar> t;
  Quat<Scalar> q;  // quaternion of R
  Quat<Scalar> u;  // quaternion of U
  Vec3<Scalar> k;
  Scalar f;
};

/// The decomposition in Shoemake's AffineParts form: t, q = quat(R), u = quat(U), k, f.
/// Precondition: d from affineDecompose. Degenerate input: as d (identity quaternions for not_finite).
/// See also affineDecompose.
template <class Scalar> ShoemakeParts<Scalar> toShoemake(const AffineDecomposition<Scalar>& d);

/// Rebuilds the full matrix T F R U K U^T (== M to the tolerance of residuals.reconstruction).
/// See also recomposeShearFree.
template <class Scalar> Mat4<Scalar> recompose(const AffineDecomposition<Scalar>& d);

/// Rebuilds the shear-free matrix T R diag(f k): the text's M_wanted = T R K with the sign folded
/// into K. It drops U, i.e. it keeps the stretch magnitudes but applies them along R's axes.
/// Which stretch goes on which axis is decided by the snuggle (see snuggle.hpp).
/// See also recompose, DecomposePolicy.
template <class Scalar> Mat4<Scalar> recomposeShearFree(const AffineDecomposition<Scalar>& d);

}  // namespace skewlab
