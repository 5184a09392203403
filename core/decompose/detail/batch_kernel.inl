// The body of the batched affine decomposition kernel, written once against a small SIMD layer and
// compiled once per instruction set: batch_avx2.cpp (8 lanes, one __m256) and batch_avx512.cpp (32
// lanes, two __m512) each define that layer and then include this file inside their anonymous namespace.
// What it does NOT do: any intrinsic of its own, any I/O, or anything at namespace scope outside
// the including file's anonymous namespace (so each ISA's copy stays private to its file).
//
// The including file provides:
//   kKernelLanes             lanes per step (a multiple of 8, <= detail::kMaxLanes)
//   SKEWLAB_SIMD             attribute for the small always-inline helpers (target ISA + inline)
//   SKEWLAB_SIMD_KERNEL      attribute for the kernel template itself (target ISA)
//   struct V                 kKernelLanes floats; a mask is a V whose lanes are all-ones or zero
//   splat zero allOnes + - * / & | andNot fmadd fmsub sqrt maxV absV select lessEq greater
//   greaterEq less equal signBit laneBits load store storeInt   (lane-wise, as named)
//   powersOfTwo(x, down, up, valid)  2^-e and 2^e for x's frexp exponent e (see batch_avx2.cpp)
//   matrixFinite(m)          whether all 16 floats at m are finite

SKEWLAB_SIMD bool anyLane(V m) { return laneBits(m) != 0; }

// The lane operations decompose_rules.inl needs beyond the layer's own: constants and eps in lanes.
SKEWLAB_SIMD V constantLike(V, double c) { return splat(float(c)); }
SKEWLAB_SIMD V epsilonLike(V) { return splat(FLT_EPSILON); }
SKEWLAB_SIMD V minV(V a, V b) { return select(less(a, b), a, b); }
SKEWLAB_SIMD V bothSet(V a, V b) { return a & b; }

// The predicates shared with the scalar path (conditioning, rank margin, wrong-hand test, snuggle tie
// rule), compiled here for this ISA.
#define SKEWLAB_RULE SKEWLAB_SIMD
#include "decompose_rules.inl"
#undef SKEWLAB_RULE

// The scalar units' constants (tolerances.hpp), in the kernel's float. The stopping tests below are
// the scalar ones compared squared (both sides >= 0), which saves square roots per step.
namespace tol = ::skewlab::detail;
constexpr float kEps = FLT_EPSILON;
constexpr int kMaxIterations = tol::kDefaultMaxIterations;
constexpr float kStepTolEps = float(tol::kStepTolEps);
constexpr float kScalingOff = float(tol::kScalingOff);
constexpr float kPredictEps = float(tol::kPredictEps);
constexpr float kJacobiRelativeEps = float(tol::kJacobiRelativeEps);
// The kernel runs the methods batch.hpp names, with the scalar path's default iteration caps.
static_assert(PolarOptions{}.maxIterations == kMaxIterations && SpectralOptions{}.maxIterations == kMaxIterations);
static_assert(kBatchPolarMethod == PolarMethod::scaled && kBatchSpectralMethod == SpectralMethod::jacobi);

// The snuggle candidates are core's table (snuggle.hpp): order o is candidates 4o .. 4o+3, which
// share their axis order; the kernel scans them in index order, so the lowest-index tie rule holds.
constexpr bool candidatesGroupedByOrder() {
  for (int i = 0; i < kSnuggleCandidateCount; ++i)
    for (int j = 0; j < 3; ++j)
      if (kSnuggleCandidates[i].axis[j] != kSnuggleCandidates[i / 4 * 4].axis[j]) return false;
  return kSnuggleCandidateCount == 24;
}
static_assert(candidatesGroupedByOrder());
constexpr int kOrderCount = kSnuggleCandidateCount / 4;
constexpr int orderAxis(int order, int j) { return kSnuggleCandidates[4 * order].axis[j]; }

struct V3 {
  V x, y, z;
};

SKEWLAB_SIMD V dot(const V3& a, const V3& b) { return fmadd(a.z, b.z, fmadd(a.y, b.y, a.x * b.x)); }
SKEWLAB_SIMD V3 cross(const V3& a, const V3& b) {
  return {fmsub(a.y, b.z, a.z * b.y), fmsub(a.z, b.x, a.x * b.z), fmsub(a.x, b.y, a.y * b.x)};
}

// A 3x3 matrix of lanes, by columns.
struct M3 {
  V3 c[3];
};

SKEWLAB_SIMD V normSquared(const M3& m) { return (dot(m.c[0], m.c[0]) + dot(m.c[1], m.c[1])) + dot(m.c[2], m.c[2]); }

// Cofactor matrix: columns q1 x q2, q2 x q0, q0 x q1, so that Q^-T = cof / det Q and det Q = q0 . cof0.
SKEWLAB_SIMD M3 cofactors(const M3& q) { return {{cross(q.c[1], q.c[2]), cross(q.c[2], q.c[0]), cross(q.c[0], q.c[1])}}; }

SKEWLAB_SIMD V& entry(M3& m, int column, int row) {
  V3& c = m.c[column];
  return row == 0 ? c.x : row == 1 ? c.y : c.z;
}
SKEWLAB_SIMD V entry(const M3& m, int column, int row) {
  const V3& c = m.c[column];
  return row == 0 ? c.x : row == 1 ? c.y : c.z;
}

// A symmetric 3x3 as its 6 entries: d[i] = a(i, i); off[pair], pair 0 = (0,1), 1 = (0,2), 2 = (1,2).
struct Sym3 {
  V d[3];
  V off[3];
};

SKEWLAB_SIMD int pairIndex(int p, int q) { return p + q - 1; }  // (0,1) -> 0, (0,2) -> 1, (1,2) -> 2

// spectral.cpp's test |a_pq| <= 16 eps sqrt|a_pp| sqrt|a_qq| or |a_pq| <= eps^2 ||S||_F, squared
// (both sides are >= 0, so the comparison is the same up to rounding) to save the square roots.
SKEWLAB_SIMD V negligible(const Sym3& a, int p, int q, V absoluteFloor2) {
  const V apq2 = a.off[pairIndex(p, q)] * a.off[pairIndex(p, q)];
  const V relative2 = splat((kJacobiRelativeEps * kEps) * (kJacobiRelativeEps * kEps)) * (absV(a.d[p]) * absV(a.d[q]));
  return lessEq(apq2, relative2) | lessEq(apq2, absoluteFloor2);
}

// One Jacobi rotation zeroing a(p, q) in the lanes of `rotate` (Golub & Van Loan, Algorithm 8.5.1,
// the formulas of spectral.cpp's jacobiRotate); v(row, column) are U's entries.
SKEWLAB_SIMD void jacobiRotate(Sym3& a, M3& v, int p, int q, V rotate) {
  const int r = 3 - p - q;
  V& apqRef = a.off[pairIndex(p, q)];
  const V apq = apqRef;
  const V theta = (a.d[q] - a.d[p]) / (splat(2.0f) * apq);
  // t = sign(theta) / (|theta| + sqrt(1 + theta^2)), the smaller root of t^2 + 2 theta t - 1 = 0.
  // For |theta| > 1/eps the scalar code uses 1 / (2 theta) (< eps / 2) because theta^2 may overflow;
  // here theta^2 = inf gives t = 0 instead: the rotation then differs from the scalar one by an
  // angle < eps / 2, below the rounding of the update itself, and one division is saved.
  const V t0 = (splat(1.0f) | signBit(theta)) / (absV(theta) + sqrt(fmadd(theta, theta, splat(1.0f))));
  const V t = rotate & t0;  // t = 0 (identity rotation) in the lanes not rotated; also drops NaN
  const V c = splat(1.0f) / sqrt(fmadd(t, t, splat(1.0f)));
  const V s = t * c;
  const V tApq = t * apq;
  a.d[p] = a.d[p] - tApq;
  a.d[q] = a.d[q] + tApq;
  apqRef = andNot(rotate, apq);  // exactly 0 where rotated, untouched elsewhere
  V& arpRef = a.off[pairIndex(r < p ? r : p, r < p ? p : r)];
  V& arqRef = a.off[pairIndex(r < q ? r : q, r < q ? q : r)];
  const V arp = arpRef, arq = arqRef;
  arpRef = fmsub(c, arp, s * arq);
  arqRef = fmadd(s, arp, c * arq);
  for (int i = 0; i < 3; ++i) {
    V& vip = entry(v, p, i);
    V& viq = entry(v, q, i);
    const V oldP = vip, oldQ = viq;
    vip = fmsub(c, oldP, s * oldQ);
    viq = fmadd(s, oldP, c * oldQ);
  }
}

// Transposes the linear parts of `count` matrices into lanes (identity padding) and returns the
// lanes with a non-finite entry anywhere in the 4x4 (affineDecompose tests all 16 entries).
SKEWLAB_SIMD unsigned loadLanes(const float* matrices, int count, M3& x) {
  alignas(64) float soa[9][kKernelLanes];
  unsigned nonFinite = 0;
  for (int l = 0; l < kKernelLanes; ++l) {
    if (l >= count) {
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) soa[c * 3 + r][l] = c == r ? 1.0f : 0.0f;
      continue;
    }
    const float* m = matrices + 16 * l;
    if (!matrixFinite(m)) nonFinite |= 1u << l;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) soa[c * 3 + r][l] = m[c * 4 + r];
  }
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) entry(x, c, r) = load(soa[c * 3 + r]);
  return nonFinite;
}

// kWantU = false (the shear-free rebuild) skips building the snuggled U: Q diag(k') needs only the
// axis order of the chosen candidate, not its signs.
template <bool kWantU> SKEWLAB_SIMD_KERNEL void kernel(const float* matrices, int count, LaneBlock& out) {
  M3 x;
  const unsigned nonFinite = loadLanes(matrices, count, x);

  // Phase 0: exact power-of-two normalisation (matrix_util.hpp's scaledByPow2 by the largest entry).
  V big = zero();
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) big = maxV(big, absV(entry(x, c, r)));
  V down, up, ok;
  powersOfTwo(big, down, up, ok);  // ok = false for a zero, subnormal, huge or non-finite largest entry
  M3 xn;
  for (int c = 0; c < 3; ++c) xn.c[c] = {x.c[c].x * down, x.c[c].y * down, x.c[c].z * down};

  // Phase 1: conditioning test (polar.hpp Phase 1), rcond = |det| / (||X||_F ||cof X||_F), finished
  // here only where the scalar path's cofactor-size guard holds (for a rank-1 X, det and cof X are
  // both rounding noise and rcond means nothing) and rcond is above the hand-off margin.
  {
    const M3 cof = cofactors(xn);
    const V normSq = normSquared(xn), cofNormSq = normSquared(cof);
    const V rcond = absV(dot(xn.c[0], cof.c[0])) / sqrt(normSq * cofNormSq);
    ok = ok & cofactorsSized(normSq, sqrt(cofNormSq)) & rcondAbove(rcond, tol::kBatchRcondEps);
  }

  // Phase 2: scaled Newton (Higham 1986), Q <- (g Q + Q^-T / g) / 2, g = sqrt(||Q^-1||_F / ||Q||_F),
  // with polar.cpp's stopping test and scaling switch, per lane. Converged lanes are frozen.
  M3 q = xn;
  V active = ok, scaling = ok;
  V previousStep2 = splat(FLT_MAX);
  V iterations = zero();
  const V stepTol2 = splat((kStepTolEps * kEps) * (kStepTolEps * kEps));
  const V scalingOff2 = splat(kScalingOff * kScalingOff);
  for (int it = 0; it < kMaxIterations && anyLane(active); ++it) {
    const M3 cof = cofactors(q);
    const V det = dot(q.c[0], cof.c[0]);
    // g^4 = ||cof||^2 / (det^2 ||Q||^2); the data is normalised, so nothing here under/overflows
    // for the lanes that passed Phase 1.
    const V g = select(scaling, sqrt(sqrt(normSquared(cof) / (det * det * normSquared(q)))), splat(1.0f));
    const V a = splat(0.5f) * g;
    const V b = splat(0.5f) / (g * det);
    M3 next;
    V step2 = zero(), size2 = zero();
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        const V qe = entry(q, c, r);
        const V n = fmadd(a, qe, b * entry(cof, c, r));
        entry(next, c, r) = n;
        const V d = n - qe;
        step2 = fmadd(d, d, step2);
        size2 = fmadd(n, n, size2);
      }
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) entry(q, c, r) = select(active, entry(next, c, r), entry(q, c, r));
    iterations = iterations + (active & splat(1.0f));
    // Converged: step <= 64 eps size, an unscaled step <= sqrt(8 eps) (predictive), or the step
    // stopped shrinking once below sqrt(eps) size.
    const V converged = lessEq(step2, stepTol2 * size2) | andNot(scaling, lessEq(step2, splat(kPredictEps * kEps))) |
                        (greaterEq(step2, previousStep2) & lessEq(previousStep2, splat(kEps) * size2));
    scaling = andNot(lessEq(step2, scalingOff2 * size2), scaling);
    active = andNot(converged, active);
    previousStep2 = step2;
  }
  ok = andNot(active, ok);  // not converged within the cap: scalar path

  // Phase 3: S = sym(Q^T X) on the normalised X (scale-free; the eigenvalues are scaled back below).
  Sym3 a;
  a.d[0] = dot(q.c[0], xn.c[0]);
  a.d[1] = dot(q.c[1], xn.c[1]);
  a.d[2] = dot(q.c[2], xn.c[2]);
  a.off[0] = splat(0.5f) * (dot(q.c[0], xn.c[1]) + dot(q.c[1], xn.c[0]));
  a.off[1] = splat(0.5f) * (dot(q.c[0], xn.c[2]) + dot(q.c[2], xn.c[0]));
  a.off[2] = splat(0.5f) * (dot(q.c[1], xn.c[2]) + dot(q.c[2], xn.c[1]));

  // Phase 4: cyclic Jacobi with spectral.cpp's tests: a pair is rotated unless negligible; a lane is
  // done when all three pairs are negligible.
  const V normS2 = fmadd(a.d[2], a.d[2], fmadd(a.d[1], a.d[1], a.d[0] * a.d[0])) +
                   splat(2.0f) * fmadd(a.off[2], a.off[2], fmadd(a.off[1], a.off[1], a.off[0] * a.off[0]));
  const V absoluteFloor2 = splat(kEps * kEps * kEps * kEps) * normS2;  // (eps^2 ||S||_F)^2
  M3 v;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) entry(v, c, r) = splat(c == r ? 1.0f : 0.0f);
  V sweeps = zero();
  V undone = ok;
  constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0;; ++sweep) {
    V diagonal = allOnes();
    for (const auto& pq : pairs) diagonal = diagonal & negligible(a, pq[0], pq[1], absoluteFloor2);
    undone = andNot(diagonal, undone);
    if (!anyLane(undone) || sweep >= kMaxIterations) break;
    sweeps = sweeps + (undone & splat(1.0f));
    for (const auto& pq : pairs) jacobiRotate(a, v, pq[0], pq[1], andNot(negligible(a, pq[0], pq[1], absoluteFloor2), undone));
  }
  ok = andNot(undone, ok);
  // affineDecompose's wrong-hand test on the normalised X (scale-free): such a lane goes to the
  // scalar path, which rebuilds its polar factor by the rank-deficient construction.
  ok = andNot(stretchIndefinite(minV(minV(a.d[0], a.d[1]), a.d[2]), sqrt(normSquared(xn))), ok);
  const V k[3] = {a.d[0] * up, a.d[1] * up, a.d[2] * up};

  // Phase 5: identity snuggle. angle(U C_i) is smallest where tr(U C_i) = 1 + 2 cos(angle) is
  // largest; tr(U C_i) = sum_j sign_j U(row j, column axis[j]). Core's candidates in core's order,
  // with snuggle.cpp's tie rule (outranks, kSnuggleTieEps).
  V bestTrace = splat(-FLT_MAX), secondTrace = splat(-FLT_MAX);
  V bestOrder = zero();
  V bestSign[3] = {splat(1.0f), splat(1.0f), splat(1.0f)};
  const V tieTol = snuggleTieTolerance(zero());
  for (int o = 0; o < kOrderCount; ++o) {
    V diag[3];
    for (int j = 0; j < 3; ++j) diag[j] = entry(v, orderAxis(o, j), j);
    for (int s = 0; s < 4; ++s) {
      const SnuggleCandidateTerms& candidate = kSnuggleCandidates[4 * o + s];
      float sign[3];
      for (int j = 0; j < 3; ++j) sign[j] = float(candidate.sign[j]);
      const V trace = fmadd(splat(sign[2]), diag[2], fmadd(splat(sign[1]), diag[1], splat(sign[0]) * diag[0]));
      const V better = outranks(trace, bestTrace, tieTol);
      secondTrace = select(better, bestTrace, maxV(secondTrace, trace));
      bestTrace = select(better, trace, bestTrace);
      bestOrder = select(better, splat(float(o)), bestOrder);
      if constexpr (kWantU)
        for (int j = 0; j < 3; ++j) bestSign[j] = select(better, splat(sign[j]), bestSign[j]);
    }
  }
  ok = ok & greaterEq(bestTrace - secondTrace, constantLike(bestTrace, tol::kBatchSnuggleMargin));
  // U' column j = sign_j U column axis[j]; k'_j = k[axis[j]].
  M3 snugU = v;
  V snugK[3] = {k[0], k[1], k[2]};
  for (int o = 1; o < kOrderCount; ++o) {
    const V isOrder = equal(bestOrder, splat(float(o)));
    for (int j = 0; j < 3; ++j) {
      const int from = orderAxis(o, j);
      snugK[j] = select(isOrder, k[from], snugK[j]);
      if constexpr (!kWantU) continue;
      snugU.c[j].x = select(isOrder, v.c[from].x, snugU.c[j].x);
      snugU.c[j].y = select(isOrder, v.c[from].y, snugU.c[j].y);
      snugU.c[j].z = select(isOrder, v.c[from].z, snugU.c[j].z);
    }
  }
  if constexpr (kWantU)
    for (int j = 0; j < 3; ++j) snugU.c[j] = {bestSign[j] * snugU.c[j].x, bestSign[j] * snugU.c[j].y, bestSign[j] * snugU.c[j].z};

  // Phase 6: f = sign det Q (factor_rotation.hpp: from Q itself).
  const V f = select(less(dot(q.c[0], cross(q.c[1], q.c[2])), zero()), splat(-1.0f), splat(1.0f));

  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      store(out.q[c * 3 + r], entry(q, c, r));
      if constexpr (kWantU) store(out.u[c * 3 + r], entry(snugU, c, r));
    }
  for (int j = 0; j < 3; ++j) store(out.k[j], snugK[j]);
  store(out.f, f);
  storeInt(out.polarIterations, iterations);
  storeInt(out.jacobiSweeps, sweeps);
  constexpr unsigned kAllLanes = ~0u >> (32 - kKernelLanes);  // kKernelLanes ones (no shift by 32)
  const unsigned padding = count >= kKernelLanes ? 0u : (kAllLanes << count) & kAllLanes;
  out.scalarLanes = ((laneBits(ok) ^ kAllLanes) | nonFinite) & ~padding;
}

// What each ISA file's decomposeLanes* entry point calls.
void runKernel(const float* matrices, int count, LaneBlock& out, bool wantU) {
  if (wantU)
    kernel<true>(matrices, count, out);
  else
    kernel<false>(matrices, count, out);
}
