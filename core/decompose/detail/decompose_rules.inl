// The decomposition's predicates written once over a lane type T: a float or double (the scalar
// units) or the SIMD kernel's V (batch_kernel.inl), so the scalar path and every kernel test the
// same expression on the same constants (tolerances.hpp). A "mask" is a bool for a scalar and a V of
// all-ones or zero lanes for the kernel; masks combine with bothSet.
// No include guard, no includes: it is textually included where the lane operations are visible,
//   * once for the scalar units, by decompose_rules.hpp inside namespace skewlab::detail with
//     SKEWLAB_RULE defined as `inline` (the scalar lane operations are in tolerances.hpp); the
//     scalar units include decompose_rules.hpp, never this file;
//   * by batch_kernel.inl inside each ISA file's anonymous namespace, with SKEWLAB_RULE defined as
//     that file's SKEWLAB_SIMD (target ISA + always_inline), so each ISA compiles its own copy.
// The includer provides, for T: greater, greaterEq, less, bothSet, operator*, operator+,
// constantLike(T, double) (the constant in T) and epsilonLike(T) (the eps of T's lanes).
// What it does NOT hold: stopping tests whose scalar and SIMD forms differ on purpose (the kernel
// compares squares to save square roots; they share the constants of tolerances.hpp instead).
#ifndef SKEWLAB_RULE
#error "decompose_rules.inl is included by decompose_rules.hpp (scalar) or batch_kernel.inl (SIMD) only"
#endif

/// Phase 1 cofactor-size guard (polar.hpp): the cofactors of the normalised X may decide anything
/// only when ||cof X||_F >= 2^-10 ||X||_F^2. For an exactly or nearly rank-1 X every 2x2 minor
/// cancels, cof X and det X are both rounding noise, and their ratio (rcond) means nothing.
/// normSq = ||X||_F^2, cofNorm = ||cof X||_F.
template <class T> SKEWLAB_RULE auto cofactorsSized(T normSq, T cofNorm) {
  return greaterEq(cofNorm, constantLike(normSq, ::skewlab::detail::kCofactorTrust) * normSq);
}

/// Phase 1 cofactor trust (polar.hpp): the size guard and rcond = |det| / (||X|| ||cof X||) >= 2^-10,
/// written as |det X| >= 2^-10 ||X||_F ||cof X||_F. Then X^-T = cof X / det X is as accurate as any
/// stable inverse at that condition; otherwise the scalar path inverts by pivoted elimination.
template <class T> SKEWLAB_RULE auto cofactorInverseTrusted(T normSq, T norm, T cofNorm, T absDet) {
  const T trust = constantLike(normSq, ::skewlab::detail::kCofactorTrust);
  return bothSet(cofactorsSized(normSq, cofNorm), greaterEq(absDet, trust * norm * cofNorm));
}

/// rcond > epsUnits eps: Phase 1's rank test (epsUnits = kSingularRcondEps, polar.hpp) and the
/// batch's hand-off margin (epsUnits = kBatchRcondEps, batch.hpp).
template <class T> SKEWLAB_RULE auto rcondAbove(T rcond, int epsUnits) {
  return greater(rcond, constantLike(rcond, epsUnits) * epsilonLike(rcond));
}

/// affineDecompose's wrong-hand test (affine.hpp): a stretch factor below -64 eps ||X||_F means det X
/// was below its own rounding error and Newton converged to the wrong hand. minK = min_i k_i.
template <class T> SKEWLAB_RULE auto stretchIndefinite(T minK, T normX) {
  return less(minK, constantLike(minK, -::skewlab::detail::kIndefiniteStretchEps) * epsilonLike(minK) * normX);
}

/// Snuggle tie rule (snuggle.hpp): a candidate trace replaces the best so far only when it is larger
/// by more than the tie tolerance, so ties go to the lowest index. tieTol = kSnuggleTieEps eps.
template <class T> SKEWLAB_RULE auto outranks(T trace, T bestTrace, T tieTol) { return greater(trace, bestTrace + tieTol); }

/// The tie tolerance in T: kSnuggleTieEps eps.
template <class T> SKEWLAB_RULE T snuggleTieTolerance(T like) {
  return constantLike(like, ::skewlab::detail::kSnuggleTieEps) * epsilonLike(like);
}

/// Jacobi's negligibility test (spectral.hpp), for a scalar T only: the off-diagonal a_pq of a
/// normalised symmetric matrix is rounding noise when |a_pq| <= absoluteFloor (eps^2 ||S||_F) or
/// a_pq^2 <= (kJacobiRelativeEps eps)^2 |a_pp a_qq|. Used by Jacobi's sweeps and by the direct
/// solver's "already diagonal" and 2x2 tests, so a repeated eigenvalue's noise is never rotated on.
/// (The SIMD kernel compares the same constants squared, see batch_kernel.inl.)
template <class T> SKEWLAB_RULE bool offDiagonalNegligible(T apq, T app, T aqq, T absoluteFloor, T eps) {
  const T relative = T(::skewlab::detail::kJacobiRelativeEps) * eps;
  const T a = apq < T(0) ? -apq : apq;
  const T d = app * aqq;
  return a <= absoluteFloor || a * a <= relative * relative * (d < T(0) ? -d : d);
}
