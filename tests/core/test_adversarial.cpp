// Adversarial matrices for affineDecompose (issue 7): ~1,000,000 matrices (Release; 200,000 in Debug,
// see kTotal) from nasty families, in float and double, each checked against the contract in
// tests/fuzz/decompose_invariants.hpp (finite parts, iteration caps, statuses, rotations, the
// reconstruction bound, the hand). Counts per family and status are printed (MESSAGE) for CI logs.
// The "regression" cases at the end are minimal reproducers of bugs found by fuzzing; each failed
// before its fix in core/decompose (see the issue 7 report for the fixes).
#include "test_decompose_helpers.hpp"

#include "../fuzz/decompose_invariants.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <string>

using namespace skewlab;
using namespace skewlab::test;

namespace {

// Total matrices over both scalar types and all families. Debug (no NDEBUG) is ~8x slower than
// Release (glm unoptimised); 200,000 keeps the Debug run near 30 s on a loaded 2-core machine.
#ifdef NDEBUG
constexpr int kTotal = 1'000'000;
constexpr const char* kBuild = "Release";
#else
constexpr int kTotal = 200'000;
constexpr const char* kBuild = "Debug";
#endif

enum class Expect { ok, singular, not_finite, ok_or_singular, any };

struct FamilyStats {
  int count = 0;
  std::map<std::string, int> statuses;
  int handChecked = 0, wrongHand = 0, polarChecked = 0, polarFar = 0, knownSubnormal = 0;
  int maxPolar = 0, maxSpectral = 0;
  double worstReconPerEps = 0;          // ok results only
  double worstSingularReconPerEps = 0;  // singular results only (polar.hpp Phase 3)
};

template <class Scalar> Mat4<Scalar> affineOf(const Mat3<double>& x, const Vec3<double>& t) {
  Mat4<double> m(x);
  m[3] = Vec4<double>(t, 1.0);
  return Mat4<Scalar>(m);
}

Mat3<double> signedPermutation(int index, bool mirror) {
  Mat3<double> p = snuggleCandidate<double>(index);
  if (mirror) p = -p;
  return p;
}

template <class Scalar> const char* typeName() { return sizeof(Scalar) == 4 ? "float" : "double"; }

// One family: makes sample i and says which status is required.
template <class Scalar> struct Family {
  const char* name;
  int weight;  // share of the per-type budget, in percent
  std::function<Mat4<Scalar>(Random&, int)> make;
  Expect expect;
};

template <class Scalar> std::vector<Family<Scalar>> families() {
  constexpr bool isFloat = sizeof(Scalar) == 4;
  std::vector<Family<Scalar>> f;
  f.push_back({"rank 0 (X = 0)", 1, [](Random& r, int) {
                 return affineOf<Scalar>(Mat3<double>(0.0), {r.uniform(-9, 9), r.uniform(-9, 9), r.uniform(-9, 9)});
               }, Expect::singular});
  // Exactly rank 1 / rank 2: small integers times a power of two, so no rounding anywhere.
  f.push_back({"rank 1 (exact integers)", 9, [](Random& r, int) {
                 auto ri = [&] { return double(r.uniform(-8, 9) > 0 ? int(r.uniform(1, 9)) : -int(r.uniform(1, 9))); };
                 const Vec3<double> u(ri(), ri(), ri()), v(ri(), ri(), ri());
                 const double s = std::ldexp(1.0, int(r.uniform(-60, 60)));
                 return affineOf<Scalar>(glm::outerProduct(u, v) * s, {1, 2, 3});
               }, Expect::singular});
  f.push_back({"rank 2 (exact integers)", 10, [](Random& r, int i) {
                 auto ri = [&] { return double(int(r.uniform(-8, 9))); };
                 Vec3<double> a(ri(), ri(), ri()), b(ri(), ri(), ri());
                 if (glm::length(glm::cross(a, b)) == 0) a = {1, 2, 3}, b = {-2, 0, 1};
                 const Vec3<double> c = a * double(int(r.uniform(-3, 4))) + b * double(int(r.uniform(-3, 4)));
                 Mat3<double> x;
                 const int k = i % 3;  // which column is the dependent one
                 x[k] = c;
                 x[(k + 1) % 3] = a;
                 x[(k + 2) % 3] = b;
                 return affineOf<Scalar>(x * std::ldexp(1.0, int(r.uniform(-60, 60))), {0, 0, 0});
               }, Expect::singular});
  // Rotated rank 2 (numerically rank 2 after rounding: either status may come out, the checker's
  // bounds apply to whichever does).
  f.push_back({"rank 2 (rotated, s = 1, s2, 0)", 8, [](Random& r, int) {
                 const double s2 = std::pow(10.0, r.uniform(-3, 0));
                 return affineOf<Scalar>(r.rotationMatrix() * diag3(1, s2, 0) * r.rotationMatrix(), {0, 1, 0});
               }, Expect::any});
  f.push_back({"scales 1e-30 .. 1e30", 12, [](Random& r, int i) {
                 const double s = std::pow(10.0, r.uniform(-30, 30));
                 const Mat3<double> mirror = i % 2 ? diag3(-1, 1, 1) : Mat3<double>(1.0);
                 return affineOf<Scalar>(r.rotationMatrix() * diag3(r.logScale(), r.logScale(), r.logScale()) * r.shear() * mirror * s,
                                         {r.uniform(-1, 1), 0, 0});
               }, Expect::ok});
  // Subnormal range: a well-conditioned X times 2^-(1..20) denorm_min-spacings above denorm_min.
  f.push_back({"denormals", 8, [](Random& r, int i) {
                 const double tiny = double(std::numeric_limits<Scalar>::denorm_min()) * std::ldexp(1.0, int(r.uniform(10, 24)));
                 const Mat3<double> mirror = i % 2 ? diag3(-1, 1, 1) : Mat3<double>(1.0);
                 return affineOf<Scalar>(r.rotationMatrix() * diag3(1, 2, 3) * mirror * tiny, {0, 0, 0});
               }, Expect::any});
  f.push_back({"NaN/Inf in one entry", 8, [](Random& r, int i) {
                 Mat4<Scalar> m = affineOf<Scalar>(r.rotationMatrix() * diag3(1, 2, 3), {1, 2, 3});
                 const Scalar bad[3] = {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::infinity(),
                                        -std::numeric_limits<Scalar>::infinity()};
                 const int slot = i % 12;  // the upper 3x4: linear part and translation
                 m[slot / 3][slot % 3] = bad[(i / 12) % 3];
                 return m;
               }, Expect::not_finite});
  f.push_back({"repeated eigenvalues", 10, [](Random& r, int i) {
                 const double a = r.logScale();
                 const Mat3<double> k = i % 3 == 0 ? diag3(a, a, a) : i % 3 == 1 ? diag3(a, a, r.logScale()) : diag3(a, r.logScale(), a);
                 const Mat3<double> u = r.rotationMatrix();
                 return affineOf<Scalar>(r.rotationMatrix() * u * k * glm::transpose(u), {0, 0, 1});
               }, Expect::ok});
  // Exact signed permutations (every 90/180 degree rotation and its mirror) times a positive
  // integer diagonal: Q = P, S = D exactly.
  f.push_back({"exact 90/180 degree rotations", 10, [](Random& r, int i) {
                 const Mat3<double> p = signedPermutation(i % 24, (i / 24) % 2 == 1);
                 const Mat3<double> d = diag3(double(int(r.uniform(1, 5))), double(int(r.uniform(1, 5))), double(int(r.uniform(1, 5))));
                 return affineOf<Scalar>(p * d, {0, 0, 0});
               }, Expect::ok});
  // Nearly singular: smallest singular value 1e-6 .. 1e-12 (double) or 1e-2 .. 1e-6 (float).
  f.push_back({isFloat ? "nearly singular (s3 = 1e-2 .. 1e-6)" : "nearly singular (s3 = 1e-6 .. 1e-12)", 24,
               [](Random& r, int i) {
                 const double s3 = isFloat ? std::pow(10.0, r.uniform(-6, -2)) : std::pow(10.0, r.uniform(-12, -6));
                 const Mat3<double> mirror = i % 2 ? diag3(1, 1, -1) : Mat3<double>(1.0);
                 return affineOf<Scalar>(r.rotationMatrix() * diag3(r.logScale(), r.logScale(), s3) * mirror * r.rotationMatrix(), {0, 0, 0});
               }, Expect::ok_or_singular});
  return f;
}

template <class Scalar> void runFamilies(int budget) {
  const double eps = double(test::eps<Scalar>());
  Random rnd(sizeof(Scalar) == 4 ? 7001 : 7002);
  int total = 0;
  for (const Family<Scalar>& fam : families<Scalar>()) {
    FamilyStats st;
    const int n = budget * fam.weight / 100;
    int failures = 0;
    for (int i = 0; i < n; ++i) {
      const Mat4<Scalar> m = fam.make(rnd, i);
      const AffineDecomposition<Scalar> d = affineDecompose(m, withDiagnostics());
      const InvariantReport rep = checkDecomposition(m, d);
      ++st.count;
      ++st.statuses[std::string(toString(d.status))];
      st.maxPolar = std::max(st.maxPolar, d.polarIterations);
      st.maxSpectral = std::max(st.maxSpectral, d.spectralIterations);
      st.knownSubnormal += rep.knownSubnormalSingular;
      bool good = rep.violation == nullptr;
      switch (fam.expect) {
        case Expect::ok: good = good && d.status == DecomposeStatus::ok; break;
        case Expect::singular: good = good && d.status == DecomposeStatus::singular; break;
        case Expect::not_finite: good = good && d.status == DecomposeStatus::not_finite; break;
        case Expect::ok_or_singular:
          good = good && (d.status == DecomposeStatus::ok || d.status == DecomposeStatus::singular);
          break;
        case Expect::any: break;
      }
      if (d.status == DecomposeStatus::singular)
        st.worstSingularReconPerEps = std::max(st.worstSingularReconPerEps, double(rep.reconstruction) / eps);
      if (d.status == DecomposeStatus::ok) {
        st.worstReconPerEps = std::max(st.worstReconPerEps, double(rep.reconstruction) / eps);
        if (rep.handChecked) {
          ++st.handChecked;
          // det R = +1 was checked; the hand: f = sign det X (checked by the checker too, counted here).
          if (d.f != (rep.det > 0 ? Scalar(1) : Scalar(-1))) ++st.wrongHand;
          // Q against an independent long-double polar factor, on every 16th sample (it costs 60 steps).
          if (i % 16 == 0) {
            ++st.polarChecked;
            const double err = frobenius<double>(Mat3<double>(d.Q) - referencePolarFactor(Mat3<Scalar>(m)));
            if (!(err <= (64 + 4 * double(rep.kappa)) * eps)) ++st.polarFar;
          }
        }
      }
      if (!good && failures++ < 5) {
        std::string what = std::string(typeName<Scalar>()) + " " + fam.name + " #" + std::to_string(i) + ": status " +
                           std::string(toString(d.status)) + ", " + (rep.violation ? rep.violation : "unexpected status");
        char buf[64];
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 3; ++r) {
            std::snprintf(buf, sizeof buf, " %.9g", double(m[c][r]));
            what += buf;
          }
        FAIL_CHECK(what);
      }
    }
    total += st.count;
    std::string line = std::string(typeName<Scalar>()) + " | " + fam.name + " | " + std::to_string(st.count) + " |";
    for (const auto& [status, count] : st.statuses) line += " " + status + " " + std::to_string(count);
    line += " | hand checked " + std::to_string(st.handChecked) + ", wrong-handed " + std::to_string(st.wrongHand) +
            " | Q vs reference " + std::to_string(st.polarChecked) + ", far " + std::to_string(st.polarFar) +
            " | max polar its " + std::to_string(st.maxPolar) + ", max spectral " + std::to_string(st.maxSpectral) +
            " | worst ok recon/eps " + std::to_string(st.worstReconPerEps) +
            " | worst singular recon/eps " + std::to_string(st.worstSingularReconPerEps) +
            (st.knownSubnormal ? " | singular only via the subnormal issue: " + std::to_string(st.knownSubnormal) : "");
    MESSAGE(line);
    CHECK(failures == 0);
    CHECK(st.wrongHand == 0);
    CHECK(st.polarFar == 0);
  }
  const std::string summary = std::string(typeName<Scalar>()) + ": " + std::to_string(total) + " adversarial matrices";
  MESSAGE(summary);
}

}  // namespace

TEST_CASE("adversarial matrices: every family, float and double, against the decomposition contract") {
  const auto start = std::chrono::steady_clock::now();
  const std::string header = std::string(kBuild) + " build: " + std::to_string(kTotal) + " matrices in total";
  MESSAGE(header);
  runFamilies<float>(kTotal / 2);
  runFamilies<double>(kTotal / 2);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string took = "adversarial matrices took " + std::to_string(seconds) + " s";
  MESSAGE(took);
}

// ---- Regression tests: minimal reproducers of bugs found by tests/fuzz (each failed before its fix). ----

TEST_CASE_TEMPLATE("regression (issue 7, fuzz): a well-conditioned X in the subnormal range is ok, not singular",
                   Scalar, float, double) {
  // Scaled Newton starts from X itself; X^-1 (~1/denorm_min) overflows, the inverse fails, and the
  // rank-deficient fallback runs: status singular, and for det X < 0 also f = +1 with k = -s_min.
  const double tiny = double(std::numeric_limits<Scalar>::denorm_min()) * (1 << 16);
  const Mat4<Scalar> m = affineOf<Scalar>(diag3(1, 2, -3) * tiny, {0, 0, 0});
  const AffineDecomposition<Scalar> d = affineDecompose(m, withDiagnostics());
  CHECK(toString(d.status) == "ok");
  CHECK(d.f == Scalar(-1));
  CHECK(std::min({d.k.x, d.k.y, d.k.z}) >= Scalar(0));
}

TEST_CASE("regression (issue 7, fuzz): plain Newton capped on a tiny X reports not_converged, not not_finite") {
  // Plain Newton halves a 1e26 iterate per step; at the cap Q ~ 1e19, R^T R overflows the residuals
  // in float, and affineDecompose demotes the finite input to not_finite.
  const Mat4<float> m = affineOf<float>(diag3(7e-26, 2e-27, 6e-26), {0, 0, 0});
  AffineOptions options = withDiagnostics();
  options.polar.method = PolarMethod::newton;
  const AffineDecomposition<float> d = affineDecompose(m, options);
  CHECK(toString(d.status) == "not_converged");
}

// The rank-deficient path is a one-sided Jacobi SVD on X itself (rank_deficient_polar.cpp).
TEST_CASE("regression (issue 7, fuzz): the rank-deficient path reconstructs X to working precision") {
  // Numerically rank 2 with spread singular values (1, 1e-6, ~eps): Jacobi on X^T X squared them, so
  // the eigenvector for 1e-12 was mixed with the null vector by ~eps / 1e-12 and Q S missed X by
  // ~eps / 1e-6 instead of the documented "working precision".
  Random rnd(77);
  double worst = 0;
  int singular = 0;
  for (int i = 0; i < 2000; ++i) {
    const Mat4<double> m = affineOf<double>(rnd.rotationMatrix() * diag3(1, 1e-6, 0) * rnd.rotationMatrix(), {0, 0, 0});
    const AffineDecomposition<double> d = affineDecompose(m, withDiagnostics());
    if (d.status != DecomposeStatus::singular) continue;
    ++singular;
    const Mat3<double> rebuilt = d.F * d.R * d.U * d.K * d.Ut;
    worst = std::max(worst, frobenius<double>(Mat3<double>(m) - rebuilt) / frobenius<double>(Mat3<double>(m)));
  }
  MESSAGE("singular " << singular << "/2000; worst singular-path reconstruction / eps: " << worst / test::eps<double>());
  REQUIRE(singular > 0);
  // 64 eps = 32 eps for Phase 3's Q S = X (its budget in test_rank_deficient_polar.cpp: the dropped
  // ~eps singular value, the columns' <= 11 eps non-orthogonality, the rotations' and Q^T X's rounding)
  // + 32 eps for the spectral step and the five-factor product (<= 17 eps on the adversarial ok
  // families, so 2x). Measured 6.9 eps; no term depends on the spread s_1 / s_2 any more.
  CHECK(worst <= 64 * test::eps<double>());
}

// The decompose fuzzer's find: every entry ~ -1.56e197, a nearly rank-1 X with det > 0.
Mat4<double> nearlyRankOneFuzzMatrix() {
  Mat4<double> m(1.0);
  const double a = -0x1.8e8e8e8e8e8e8p+655;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = a;
  m[0][0] = -0x1.8e8e8e8e82902p+655;
  m[1][1] = -0x1.8e8f6e8e8e8e8p+655;
  m[2][2] = -0x1.8e8e8e8e8f6e8p+655;
  return m;
}

TEST_CASE("regression (issue 7, fuzz): a nearly rank-1 X with kappa_F ~ 1e12 keeps its hand") {
  // Found by skewlab_fuzz_decompose: det X > 0 (confirmed in __float128), kappa_F = 9.2e11 (double
  // eps kappa ~ 2e-4: the hand is determined), yet status ok with f = -1 and k = -7.6e185 (S not PSD).
  // The cofactor inverse/determinant of a nearly rank-1 matrix errs by ~eps ||X||^3, not eps ||X|| ||adj X||.
  const Mat4<double> m = nearlyRankOneFuzzMatrix();
  const AffineDecomposition<double> d = affineDecompose(m, withDiagnostics());
  // The hand must be right whichever path decides it (pivoted inverse; indefinite-stretch recovery).
  CHECK(d.f == 1.0);
  CHECK(std::min({d.k.x, d.k.y, d.k.z}) >= 0.0);
  const InvariantReport rep = checkDecomposition(m, d);
  CHECK(rep.det > 0);
  CHECK(rep.violation == nullptr);
}

// Fixed by the pivoted inverse in polar's conditioning test: the cofactor inverse cancelled for this
// nearly rank-1 X, its det sign came out wrong and the matrix was misjudged.
TEST_CASE("regression (issue 7, fuzz): the nearly rank-1 X above is ok, not singular") {
  const Mat4<double> m = nearlyRankOneFuzzMatrix();
  CHECK(toString(affineDecompose(m, withDiagnostics()).status) == "ok");
}

// Found by skewlab_fuzz_decompose (the checker's SVD-based kappa_F): a mirrored, nearly rank-1 X with
// s = (1, 5.3e-13, 2.9e-13) ||X|| and kappa_F = 3.9e12. Newton's stretch comes out indefinite (the
// polar factor's condition ~1 / (s2 + s3) ~ 1e12), affineDecompose recovers through the rank-deficient
// path, and that path used to force det Q = +1 although s3 ~ 1300 eps s1 is well above its drop
// threshold: f = +1 with k = -2.9e-13 ||X|| (S not PSD). Fixed in rank_deficient_polar.cpp: a kept
// third singular value keeps X's hand.
TEST_CASE("regression (issue 7, fuzz): the rank-deficient path keeps the hand of a mirrored X with s3 > 8 eps s1") {
  const double v[16] = {0x0.00000000000ecp-1022, 0x0.00000007a0036p-1022, -0x1p+897, 0, 0x1.a7a7a7a7ab6ffp+936,
                        0x1.a7a7a7a7a7a7ap+936, 0x1.a7a7a7a7a7a7ap+936, 0, 0x1.a7a7a7a7a7a7ap+936, 0x1.a7a7a7a7a7a7ap+936,
                        0x1.a7a7a7a7a3f7ap+936, 0, 0x1.a7a7a7a7a7a7ap+936, 0x1.a7a7a7a7a7a7ap+936, 0x1.00000007a7a7ap-1015, 1};
  Mat4<double> m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v[c * 4 + r];
  const AffineDecomposition<double> d = affineDecompose(m, withDiagnostics());
  const InvariantReport rep = checkDecomposition(m, d);
  CHECK(rep.det < 0);
  CHECK(d.f == -1.0);
  // The contract's singular bound on -min(k): 128 eps ||X||_F (decompose_invariants.hpp).
  CHECK(double(std::min({d.k.x, d.k.y, d.k.z})) >= -128 * test::eps<double>() * double(rep.normX));
  CHECK(rep.violation == nullptr);
}

// Found by skewlab_fuzz_decompose with the checker's SVD-based kappa_F: plain Newton on a nearly
// rank-1 X at a large scale. X^-T is negligible against X there, so Q_1 = X / 2 exactly; the loop
// inverted Q_1 through the adjugate, whose determinant cancels to exactly 0 for this X, and the guard
// fell back to the rank-deficient path: status singular for kappa_F = 5.0e9, where the contract
// (decompose_invariants.hpp) requires a non-singular status (plain Newton, which needs ~log2(1e144)
// steps here, reports not_converged). plainNewton now inverts the power-of-two-normalised iterate by
// pivoted elimination.
TEST_CASE("regression (issue 7, fuzz): plain Newton on a nearly rank-1 X at scale 1e144 is not called singular") {
  const double a = -0x1.dddddddddddddp+478;
  Mat4<double> m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = a;
  m[1][1] = -0x1.ddddddd48ddddp+478;
  m[2][2] = -0x1.ddddddfdd0007p+478;
  m[3][0] = 0x0.00000000000ffp-1022;
  AffineOptions options = withDiagnostics();
  options.polar.method = PolarMethod::newton;
  options.spectral.method = SpectralMethod::qr;
  options.spectral.qrShift = false;
  const AffineDecomposition<double> d = affineDecompose(m, options);
  const InvariantReport rep = checkDecomposition(m, d, options);
  CHECK(rep.kappa < 1e10L);
  CHECK(toString(d.status) != "singular");
  CHECK(rep.violation == nullptr);
}

namespace {
// A fuzz reproducer's affine matrix: the 12 entries of its upper 3x4, column-major, last row 0 0 0 1.
Mat4<double> affineFromColumns(const double (&entries)[12]) {
  Mat4<double> m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = entries[c * 3 + r];
  return m;
}
}  // namespace

// Found by skewlab_fuzz_decompose in CI (2026-12-15): shifted QR spectral on the S of a graded X
// (||X||_F 2.7e296, the other two singular values ~1e282, kappa_F 4.9e14). Gram-Schmidt QR called
// the small trailing columns "dependent" (remainder <= 16 eps ||A||), substituted an arbitrary
// direction and zeroed what that left below the diagonal, losing ~eps ||S|| per step: 19 steps
// without converging, eigenvalues -4.2e282 and -4.5e282 (-75 eps ||S||), which sent X down the
// rank-deficient path (status singular) with a reconstruction of 129 eps > the contract's 128.
// qrDecompose is now Givens QR (backward stable, no tolerance).
TEST_CASE("regression (fuzz, CI): shifted QR on a graded S converges to non-negative eigenvalues") {
  const double entries[12] = {0x1.3000000003fecp-1020,  0x1.a7a287ab6p+248,      0x1.a7a7a7ap+984,
                              0x1.a7a79fa7a7a7ap+936,   0x1.a7a7a7a7a7a7ap+936,  0x0.0ec297a7a7a7ap-1022,
                              0x0.1210013p-1022,        0x1.a0000000003p+936,    0x1.a7a7d7a7a7a7ap+936,
                              0x0.00000007a7a7ap-1022,  0.0,                     0.0};
  const Mat4<double> m = affineFromColumns(entries);
  AffineOptions options = withDiagnostics();
  options.spectral.method = SpectralMethod::qr;
  options.snuggleReference = glm::mat3_cast(glm::normalize(Quat<double>(1, 1, 1, 1)));
  const AffineDecomposition<double> d = affineDecompose(m, options);
  const InvariantReport rep = checkDecomposition(m, d, options);
  CHECK(rep.kappa < 1e15L);
  CHECK(toString(d.status) == "ok");
  CHECK(d.spectralIterations < options.spectral.maxIterations);
  CHECK(rep.violation == nullptr);
  // The default (Jacobi) route gives the same stretch factors: the two spectral methods cross-check.
  const AffineDecomposition<double> viaJacobi = affineDecompose(m, withDiagnostics());
  std::array<double, 3> kq{d.k.x, d.k.y, d.k.z}, kj{viaJacobi.k.x, viaJacobi.k.y, viaJacobi.k.z};
  std::sort(kq.begin(), kq.end());
  std::sort(kj.begin(), kj.end());
  // Both backward stable on the same S: eigenvalues within 16 eps ||S||_F of it each (spectral.hpp).
  for (int i = 0; i < 3; ++i) CHECK(std::abs(kq[i] - kj[i]) <= 32 * test::eps<double>() * double(rep.normX));
}

// Found by skewlab_fuzz_decompose (FUZZ_SEED=1) right after the switch to Givens QR: X nearly rank 2
// with a column ~1e-173 beside ~1e144, so the power-of-two-normalised S has subnormal entries. The
// Givens c, s computed from subnormal x, y had c^2 + s^2 = 1 +- 1e-3 and scaled rather than rotated
// the large entries: S - U K U^T = 5e-11 ||S||. c, s are now renormalised.
TEST_CASE("regression (fuzz): unshifted QR on an S with subnormal entries reconstructs to working precision") {
  const double entries[12] = {-0x1.dddddddddddddp+478, -0x1.dddddddddddddp+478, -0x1.ddddde3ddddddp+478,
                              0x1.c1c1c1c1cddddp-574,  0x0.11c1c1c1c1c1cp-1022, 0x1.61c1c1c1c1cp-670,
                              0x1.c1c1c1c161616p-574,  0x1.c1c1c1cp-574,        -0x1.c1c1c1c1c1c1cp+466,
                              0x0.0002c00ddddddp-1022, 0x1.2010062p-541,        0x0.0000000ddddddp-1022};
  const Mat4<double> m = affineFromColumns(entries);
  AffineOptions options = withDiagnostics();
  options.polar.method = PolarMethod::newton;
  options.spectral.method = SpectralMethod::qr;
  options.spectral.qrShift = false;
  const AffineDecomposition<double> d = affineDecompose(m, options);
  const InvariantReport rep = checkDecomposition(m, d, options);
  CHECK(toString(d.status) == "singular");  // kappa_F is infinite to long double (s3 ~ 1e-173 / 1e144)
  CHECK(rep.violation == nullptr);
  // The contract's 128 eps for a singular status; the old result was 5.1e-11 = 2.3e5 eps.
  CHECK(rep.reconstruction <= 128 * test::eps<double>());
}
