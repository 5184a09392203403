// The full affine decomposition M = T F R U K U^T and its recompositions.
#include "affine.hpp"

#include <algorithm>

#include "detail/decompose_rules.hpp"
#include "detail/matrix_util.hpp"

#include "../transform.hpp"

namespace skewlab {

namespace {

using namespace detail;

template <class Scalar> AffineDecomposition<Scalar> identityParts(DecomposeStatus status) {
  AffineDecomposition<Scalar> d{};
  const Mat3<Scalar> i = identity3<Scalar>();
  d.status = status;
  d.t = Vec3<Scalar>(Scalar(0));
  d.T = Mat4<Scalar>(Scalar(1));
  d.X = d.Q = d.S = d.F = d.R = d.U = d.K = d.Ut = i;
  d.f = Scalar(1);
  d.k = Vec3<Scalar>(Scalar(1));
  d.polarIterations = 0;
  d.polarConverged = false;
  d.spectralIterations = 0;
  d.snuggleIndex = 0;
  d.snuggleAngleRad = Scalar(0);
  d.snuggleCandidateAnglesRad.fill(Scalar(0));
  d.residuals = {Scalar(0), Scalar(0), Scalar(0)};
  return d;
}

template <class Scalar> bool allPartsFinite(const AffineDecomposition<Scalar>& d, bool withResiduals) {
  return allFinite(d.t) && allFinite(d.Q) && allFinite(d.S) && allFinite(d.R) && allFinite(d.U) && allFinite(d.k) &&
         (!withResiduals || (std::isfinite(d.residuals.reconstruction) && std::isfinite(d.residuals.orthogonality) &&
                             std::isfinite(d.residuals.symmetry)));
}

}  // namespace

template <class Scalar> AffineDecomposition<Scalar> affineDecompose(const Mat4<Scalar>& m, const AffineOptions& options) {
  if (!allFinite(m)) return identityParts<Scalar>(DecomposeStatus::not_finite);
  AffineDecomposition<Scalar> d{};

  // Phase 1: M = T X.
  const TranslationFactors<Scalar> translation = factorTranslation(m);
  d.t = translation.t;
  d.T = translation.T;
  d.X = translation.X;

  // Phase 2: X = Q S.  Phase 3: Q = F R, the sign from det Q itself (see factor_rotation.hpp).
  const auto adoptPolar = [&d](const PolarResult<Scalar>& p) {
    d.Q = p.Q;
    d.S = p.S;
    d.polarIterations = p.iterations;
    d.polarMethodUsed = p.methodUsed;
    d.polarConverged = p.converged;
    const RotationFactors<Scalar> rotation = factorRotation(d.Q);
    d.f = rotation.f;
    d.F = identity3<Scalar>() * d.f;
    d.R = rotation.R;
  };
  PolarResult<Scalar> polar = polarDecompose(d.X, options.polar);
  adoptPolar(polar);

  // Phase 4: S = U K U^T, then the snuggle among the 24 equivalent (U, k).
  SpectralResult<Scalar> spectral = spectralDecompose(d.S, options.spectral);
  // A converged polar factor makes S positive semidefinite up to rounding (|k_i| <= a few eps ||X||).
  // A clearly negative k means det X was below its own rounding error (a nearly rank-deficient X
  // whose cofactors cancelled) and Newton converged to the wrong hand: rebuild Q by the
  // rank-deficient construction instead (status singular, a valid hand-consistent choice).
  const Scalar minK = std::min({spectral.k.x, spectral.k.y, spectral.k.z});
  if (polar.status == DecomposeStatus::ok && stretchIndefinite(minK, frobeniusNorm(d.X))) {
    PolarOptions recovery = options.polar;
    recovery.rankDeficientPath = true;
    polar = polarDecompose(d.X, recovery);
    adoptPolar(polar);
    spectral = spectralDecompose(d.S, options.spectral);
  }
  d.spectralIterations = spectral.iterations;
  d.spectralMethodUsed = spectral.methodUsed;
  const Mat3<Scalar> reference = options.snuggleReference ? Mat3<Scalar>(*options.snuggleReference) : identity3<Scalar>();
  const SnuggleResult<Scalar> snug =
      snuggle(spectral.U, spectral.k, reference, options.candidateAngles ? SnuggleAngles::all : SnuggleAngles::chosen);
  d.U = snug.U;
  d.k = snug.k;
  d.K = Mat3<Scalar>(Scalar(1));
  for (int i = 0; i < 3; ++i) d.K[i][i] = d.k[i];
  d.Ut = glm::transpose(d.U);
  d.snuggleIndex = snug.index;
  d.snuggleAngleRad = snug.angleRad;
  d.snuggleCandidateAnglesRad = snug.candidateAnglesRad;

  // Residuals (optional).
  if (options.computeResiduals) {
    const Mat3<Scalar> identity = identity3<Scalar>();
    const Scalar normX = frobeniusNorm(d.X);
    const Mat3<Scalar> rebuilt = d.F * d.R * d.U * d.K * d.Ut;
    d.residuals.reconstruction = normX > Scalar(0) ? frobeniusNorm(d.X - rebuilt) / normX : frobeniusNorm(rebuilt);
    d.residuals.orthogonality = std::max(frobeniusNorm(glm::transpose(d.R) * d.R - identity),
                                         frobeniusNorm(d.Ut * d.U - identity));
    const Mat3<Scalar> qtx = glm::transpose(d.Q) * d.X;
    d.residuals.symmetry = normX > Scalar(0) ? frobeniusNorm(qtx - glm::transpose(qtx)) / (Scalar(2) * normX) : Scalar(0);
  } else {
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    d.residuals = {nan, nan, nan};
  }

  // Status, highest priority first.
  if (polar.status == DecomposeStatus::not_finite) return identityParts<Scalar>(DecomposeStatus::not_finite);
  // The input was finite: a non-finite part means a capped iterate overflowed, i.e. not converged.
  // T and X are exact copies of M's entries, so they stay; the other factors become placeholders.
  if (!allPartsFinite(d, options.computeResiduals)) {
    AffineDecomposition<Scalar> capped = identityParts<Scalar>(DecomposeStatus::not_converged);
    capped.t = d.t;
    capped.T = d.T;
    capped.X = d.X;
    capped.polarIterations = d.polarIterations;
    return capped;
  }
  if (polar.status == DecomposeStatus::singular)
    d.status = DecomposeStatus::singular;
  else if (!polar.converged || !spectral.converged)
    d.status = DecomposeStatus::not_converged;
  else
    d.status = DecomposeStatus::ok;
  return d;
}

template <class Scalar> ShoemakeParts<Scalar> toShoemake(const AffineDecomposition<Scalar>& d) {
  return {d.t, glm::quat_cast(d.R), glm::quat_cast(d.U), d.k, d.f};
}

template <class Scalar> Mat4<Scalar> recompose(const AffineDecomposition<Scalar>& d) {
  return affineMatrix(d.F * d.R * d.U * d.K * d.Ut, d.t);
}

template <class Scalar> Mat4<Scalar> recomposeShearFree(const AffineDecomposition<Scalar>& d) {
  Mat3<Scalar> linear = d.R;
  for (int i = 0; i < 3; ++i) linear[i] *= d.f * d.k[i];  // R diag(f k): scale R's columns
  return affineMatrix(linear, d.t);
}

template AffineDecomposition<float> affineDecompose(const Mat4<float>&, const AffineOptions&);
template AffineDecomposition<double> affineDecompose(const Mat4<double>&, const AffineOptions&);
template ShoemakeParts<float> toShoemake(const AffineDecomposition<float>&);
template ShoemakeParts<double> toShoemake(const AffineDecomposition<double>&);
template Mat4<float> recompose(const AffineDecomposition<float>&);
template Mat4<double> recompose(const AffineDecomposition<double>&);
template Mat4<float> recomposeShearFree(const AffineDecomposition<float>&);
template Mat4<double> recomposeShearFree(const AffineDecomposition<double>&);

}  // namespace skewlab
