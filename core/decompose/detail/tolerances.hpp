#pragma once
// The tolerances and iteration caps of the decomposition: every such constant of the scalar units
// (polar.cpp, polar_quaternion.cpp, rank_deficient_polar.cpp, spectral.cpp, spectral_direct.cpp,
// snuggle.cpp, affine.cpp), of the SIMD batch kernel (batch_kernel.inl) and of the decompose
// policies' uniform-scale test (policies/decompose.cpp) is defined here, plus the lane operations
// that let the predicates written once in decompose_rules.inl run on a plain float or double.
// Each constant is in units of the working type's eps unless its name says otherwise; its
// justification is in the header named beside it, which states the rule. What stays in the units
// are bounds with no tunable number: eps^2 ||S||_F floors, 1/eps overflow guards, sqrt(eps) ||Q||_F.
// It does NOT hold an algorithm, and nothing here depends on glm. Internal (not installed).
#include <limits>

namespace skewlab::detail {

/// Default cap of both Newton methods, of Jacobi sweeps and of QR steps (PolarOptions and
/// SpectralOptions::maxIterations; the batch kernel runs with the defaults). polar.hpp, spectral.hpp.
inline constexpr int kDefaultMaxIterations = 20;
/// Phase 1 rank test: rcond <= 8 eps takes the rank-deficient path. polar.hpp Phase 1.
inline constexpr int kSingularRcondEps = 8;
/// Phase 1 cofactor trust: X^-T = cof X / det X is used only when ||cof X||_F >= 2^-10 ||X||_F^2
/// and rcond >= 2^-10 (otherwise pivoted elimination). polar.hpp Phase 1.
inline constexpr double kCofactorTrust = 1.0 / 1024;
/// Phase 2 stop: ||Q_{i+1} - Q_i||_F <= 64 eps ||Q_{i+1}||_F. polar.hpp Phase 2.
inline constexpr int kStepTolEps = 64;
/// Phase 2 predictive stop: an unscaled step <= sqrt(8 eps). polar.hpp Phase 2.
inline constexpr int kPredictEps = 8;
/// Phase 2: scaling switched off once a step is <= 1e-2 ||Q||_F (a ratio, not in eps). polar.hpp Phase 2.
inline constexpr double kScalingOff = 1e-2;
/// Jacobi: pair (p, q) negligible when |s_pq| <= 16 eps sqrt(|s_pp| |s_qq|) (or <= eps^2 ||S||_F).
/// spectral.hpp.
inline constexpr int kJacobiRelativeEps = 16;
/// Snuggle: candidate traces within 8 eps of the best are ties, won by the lowest index. snuggle.hpp.
inline constexpr int kSnuggleTieEps = 8;
/// affineDecompose: a stretch factor below -64 eps ||X||_F means Newton converged to the wrong hand;
/// the polar factor is rebuilt by the rank-deficient path. affine.hpp.
inline constexpr int kIndefiniteStretchEps = 64;

/// Shifted QR iteration (SpectralMethod::qr): an off-diagonal entry <= 4 eps ||S||_F is deflated.
/// spectral.hpp.
inline constexpr int kQrDeflationEps = 4;

/// Halley steps at most, on quaternionPolar's quartic and on directEigen's cubic (2-4 in practice).
/// polar_quaternion.hpp Phase 4, spectral_direct.hpp Phase 2.
inline constexpr int kMaxHalleySteps = 8;
/// quaternionPolar Phase 4, double input: stop once a Halley step is <= 8 eps l. polar_quaternion.hpp.
inline constexpr int kQuaternionRootStepEps = 8;
/// quaternionPolar Phase 4, float input: stop once a Halley step is <= 2^-13 l (a ratio, not in eps):
/// Halley's error after such a step is ~K 2^-39 l with K ~ (l / gap)^2, gap = 2 (s2 + s3), below what a
/// float Q shows unless s2 + s3 < ~0.03 l, and the acceptance test hands those rare cases to scaled
/// Newton. polar_quaternion.hpp.
inline constexpr double kQuaternionFloatRootStep = 1.0 / 8192;
/// Acceptance threshold of quaternionPolar for double input, in units of double's eps (for float
/// input it is one float eps): ||skew(Q^T X)||_F <= 64 eps ||X||_F. With Q orthogonal,
/// X - Q S = Q skew(Q^T X), so the test bounds the reconstruction error directly. On the
/// benchmark's conditioned families the double residual's largest value is ~45 eps (near-singular
/// set, sigma_min = 1e-6 sigma_max); 64 leaves a margin while still rejecting a Q off by more than
/// ~64 eps / sigma. polar_quaternion.hpp Phase 6.
inline constexpr double kQuaternionPolarAcceptEps = 64.0;

/// directEigen Phase 2: stop once a Halley step on the shifted cubic is <= 4 eps mu (in double).
/// spectral_direct.hpp.
inline constexpr int kDirectRootStepEps = 4;
/// Acceptance threshold of directEigen for double input, in units of double's eps (for float input
/// it is one float eps): U^T S U is diagonal to this relative level, which bounds
/// ||S - U K U^T||_F / ||S||_F by the same amount (U orthogonal). The method is backward stable in
/// practice (residuals of a few eps, Eberly 2014); 32 rejects a failed eigenvector while never
/// rejecting rounding noise on the test families. spectral_direct.hpp Phase 5.
inline constexpr double kDirectEigenAcceptEps = 32.0;

/// Sweep cap of oneSidedJacobiSvd (rank_deficient_polar.hpp). Cyclic Jacobi converges quadratically
/// once the columns are roughly orthogonal (Wilkinson 1962; for one-sided Jacobi, Demmel & Veselic
/// 1992, section 4): on a 3x3 that is 2-3 sweeps after 1-2 linear ones, plus one sweep that finds
/// nothing to rotate: the seeded families of tests/core/test_rank_deficient_polar.cpp need at most 5
/// in float, 6 in double, and the test holds the cap to a 2x margin over that. 16 is a >2x margin
/// that still bounds the cost (16 x 3 rotations) for input that somehow never passes the test; the
/// columns are then as orthogonal as the last sweep left them, and the construction stays valid.
inline constexpr int kOneSidedJacobiMaxSweeps = 16;
/// oneSidedJacobiSvd: pairs (p, q) with |a_p . a_q| <= 8 eps |a_p| |a_q| are left alone. The computed
/// dot product of two 3-vectors errs by up to gamma_3 |a_p| |a_q| ~ 3 eps |a_p| |a_q| (Higham,
/// Accuracy and Stability, 3.1), and a rotation leaves its own pair orthogonal only to ~2 eps
/// relative, so a threshold at or below ~5 eps could keep rotating on rounding noise; 8 eps stops
/// reliably and is still orthogonal to working precision. rank_deficient_polar.hpp.
inline constexpr int kOneSidedJacobiTolEps = 8;

/// DecomposePolicy's uniform-scale test: the Gram matrix G of a world's linear part is uniform when
/// ||G - (tr G / 3) I||_F <= 128 eps (tr G / 3). policies/decompose.hpp.
inline constexpr int kUniformScaleEps = 128;

/// Batch hand-off (batch.hpp): a SIMD lane whose rcond is <= 64 eps goes to the scalar path. Both
/// compute rcond to a few eps *relative*, so 8x the scalar threshold makes sure no lane the scalar
/// path would call singular is finished by the kernel.
inline constexpr int kBatchRcondEps = 64;
/// Batch hand-off: a lane whose best and second-best snuggle traces are closer than 1e-3 (a ratio
/// of trace, not in eps) goes to the scalar path, which then makes the near-tie choice. batch.hpp.
inline constexpr double kBatchSnuggleMargin = 1e-3;

static_assert(kBatchRcondEps >= 8 * kSingularRcondEps, "the batch must hand off every lane the scalar path may call singular");
static_assert(kCofactorTrust > kBatchRcondEps * double(std::numeric_limits<float>::epsilon()),
              "a lane whose cofactors are trusted is above the batch's rank margin");
static_assert(kBatchSnuggleMargin > 64 * kSnuggleTieEps * double(std::numeric_limits<float>::epsilon()),
              "the batch's snuggle margin must dwarf the tie tolerance, so the kernel never decides a tie");

// Lane operations on a plain float or double, named as the SIMD layers name theirs (see
// batch_kernel.inl), so that decompose_rules.inl reads the same for both. A mask is a bool here.
inline bool greater(float a, float b) { return a > b; }
inline bool greater(double a, double b) { return a > b; }
inline bool greaterEq(float a, float b) { return a >= b; }
inline bool greaterEq(double a, double b) { return a >= b; }
/// Both masks set (for a scalar: a && b; both sides are plain comparisons, so nothing is skipped).
inline bool bothSet(bool a, bool b) { return a && b; }
inline bool less(float a, float b) { return a < b; }
inline bool less(double a, double b) { return a < b; }
/// The constant c in the lane type of `like` (here: the scalar type).
inline float constantLike(float, double c) { return float(c); }
inline double constantLike(double, double c) { return c; }
/// eps of the lane type of `like`.
inline float epsilonLike(float) { return std::numeric_limits<float>::epsilon(); }
inline double epsilonLike(double) { return std::numeric_limits<double>::epsilon(); }

}  // namespace skewlab::detail
