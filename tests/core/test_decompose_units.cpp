// Unit tests of the decomposition building blocks: names, translation and rotation factors, QR,
// spectral methods, snuggle candidates and tie-breaking, polar iteration behaviour.
#include "test_decompose_helpers.hpp"

#include "decompose/affine.hpp"
#include "decompose/batch.hpp"
#include "decompose/detail/qr.hpp"
#include "decompose/detail/tolerances.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace skewlab;
using namespace skewlab::test;

// Note: statuses are compared inside (( )) so doctest does not try to stringify them (its unqualified
// toString() would find skewlab::toString(DecomposeStatus) by ADL and fail to concatenate it).

TEST_CASE("decompose names: status, polar and spectral methods round-trip") {
  CHECK(toString(DecomposeStatus::ok) == "ok");
  CHECK(toString(DecomposeStatus::singular) == "singular");
  CHECK(toString(DecomposeStatus::not_finite) == "not_finite");
  CHECK(toString(DecomposeStatus::not_converged) == "not_converged");
  for (PolarMethod m : {PolarMethod::newton, PolarMethod::scaled, PolarMethod::quaternion})
    CHECK((parsePolarMethod(toString(m)) == m));
  for (SpectralMethod m : {SpectralMethod::jacobi, SpectralMethod::qr, SpectralMethod::direct})
    CHECK((parseSpectralMethod(toString(m)) == m));
  CHECK_FALSE(parsePolarMethod("Newton").has_value());
  CHECK_FALSE(parseSpectralMethod("").has_value());
  // The per-call defaults are the non-iterative methods; the batch kernels implement the iterative ones.
  CHECK((PolarOptions{}.method == PolarMethod::quaternion));
  CHECK((SpectralOptions{}.method == SpectralMethod::direct));
  CHECK((kBatchPolarMethod == PolarMethod::scaled));
  CHECK((kBatchSpectralMethod == SpectralMethod::jacobi));
}

TEST_CASE_TEMPLATE("factorTranslation: M = T X exactly", Scalar, float, double) {
  Random rnd(11);
  Mat4<Scalar> m(Mat3<Scalar>(rnd.rotationMatrix() * diag3(2, 3, 4)));
  m[3] = Vec4<Scalar>(Scalar(1), Scalar(-2), Scalar(3), Scalar(1));
  const TranslationFactors<Scalar> f = factorTranslation(m);
  CHECK(f.t == Vec3<Scalar>(Scalar(1), Scalar(-2), Scalar(3)));
  CHECK(f.T * Mat4<Scalar>(f.X) == m);  // products with 0/1 entries are exact
  CHECK(f.T[3][3] == Scalar(1));
}

TEST_CASE_TEMPLATE("factorRotation: f from det Q itself", Scalar, float, double) {
  const Mat3<Scalar> mirror(diag3(-1, 1, 1));
  const RotationFactors<Scalar> a = factorRotation(mirror);
  CHECK(a.f == Scalar(-1));
  CHECK(a.R == Mat3<Scalar>(diag3(1, -1, -1)));
  const RotationFactors<Scalar> b = factorRotation(Mat3<Scalar>(rotZ(0.3)));
  CHECK(b.f == Scalar(1));
  // A rank-deficient X has det 0; the classic code would take f from that (always +1). Here f must
  // match the Q actually returned, so that R = f Q is a rotation whatever the completion chose.
  const Mat3<Scalar> singular(diag3(-2, 3, 0));
  const PolarResult<Scalar> p = polarDecompose(singular);
  const RotationFactors<Scalar> c = factorRotation(p.Q);
  CHECK(glm::determinant(c.R) > Scalar(0.5));
}

TEST_CASE_TEMPLATE("qrDecompose: A = Q R, Q proper orthonormal, R upper triangular", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  Random rnd(12);
  auto check = [&](const Mat3<double>& ad) {
    const Mat3<Scalar> a(ad);
    const QrResult<Scalar> qr = qrDecompose(a);
    const Mat3<double> q(qr.Q), r(qr.R);
    const double scale = std::max(frobenius<double>(Mat3<double>(a)), 1e-300);
    // Three Givens rotations: each rounds c, s and the rotated entries to ~1 eps, so Q is orthogonal
    // to a few eps per entry (32 eps in F-norm) and A - Q R is ~6 eps ||A|| (16 eps: 2.5x margin).
    CHECK(frobenius<double>(glm::transpose(q) * q - Mat3<double>(1.0)) <= 32 * eps);
    CHECK(std::abs(glm::determinant(q) - 1.0) <= 48 * eps);
    CHECK(frobenius<double>(Mat3<double>(a) - q * r) <= 16 * eps * scale);
    CHECK(r[0][1] == 0.0);
    CHECK(r[0][2] == 0.0);
    CHECK(r[1][2] == 0.0);
  };
  for (int i = 0; i < 200; ++i) check(rnd.rotationMatrix() * diag3(rnd.logScale(), rnd.logScale(), rnd.logScale()) * rnd.shear());
  Mat3<double> dependent(1.0);
  dependent[0] = Vec3<double>(1, 2, 3);
  dependent[1] = dependent[0] * 2.0;  // a1 = 2 a0: the cross-product fallback supplies q1
  dependent[2] = Vec3<double>(0, 1, 0);
  check(dependent);
  Mat3<double> zeroColumn = rnd.rotationMatrix();
  zeroColumn[0] = Vec3<double>(0.0);
  check(zeroColumn);
  check(Mat3<double>(0.0));
  check(diag3(-1, 2, 3));  // det < 0: r22 takes the sign
  // A graded S with a subnormal column (found by skewlab_fuzz_decompose: from subnormal x, y the
  // Givens c, s had c^2 + s^2 = 1 +- 1e-3, and A - Q R was 4e-11 ||A|| in double).
  const double sub = double(std::numeric_limits<Scalar>::denorm_min());
  Mat3<double> graded;
  graded[0] = Vec3<double>(0.8083, -530 * sub, 6.19e-5);
  graded[1] = Vec3<double>(-530 * sub, -1300 * sub, 380 * sub);
  graded[2] = Vec3<double>(6.19e-5, 380 * sub, 8.76e-5);
  check(graded);
  graded[0].x = 0;  // and with the subnormal column first
  check(glm::transpose(graded));
}

// The spread that broke Gram-Schmidt QR (regression in test_adversarial.cpp): an eigenvalue 1 and two
// of ~20 and ~50 eps, coupled. QR must be backward stable column by column, not just overall.
TEST_CASE_TEMPLATE("qrDecompose and shifted QR iteration on a graded matrix (columns of 1 and ~eps)", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  Random rnd(31);
  for (int trial = 0; trial < 100; ++trial) {
    // V mixes the small pair freely and tilts them against the large axis by ~10 eps.
    const double tilt = 10 * eps * rnd.uniform(-1, 1);
    const double turn = rnd.uniform(0, 6.283185307179586);
    const Mat3<double> v = glm::mat3_cast(glm::angleAxis(turn, Vec3<double>(1, 0, 0)) * glm::angleAxis(tilt, Vec3<double>(0, 0, 1)));
    const double small1 = 20 * eps * rnd.uniform(0.5, 1.5), small2 = 50 * eps * rnd.uniform(0.5, 1.5);
    const Mat3<Scalar> s(v * diag3(1, small1, small2) * glm::transpose(v));
    const double normS = frobenius<double>(Mat3<double>(s));
    // The QR factorisation itself, on S - mu I with mu at the small eigenvalues (the iteration's case).
    const Mat3<Scalar> shifted = s - Mat3<Scalar>(Scalar(small1));
    const QrResult<Scalar> qr = qrDecompose(shifted);
    CHECK(frobenius<double>(Mat3<double>(shifted) - Mat3<double>(qr.Q) * Mat3<double>(qr.R)) <= 16 * eps * frobenius<double>(Mat3<double>(shifted)));
    SpectralOptions options;
    options.method = SpectralMethod::qr;
    const SpectralResult<Scalar> r = spectralDecompose(s, options);
    CHECK(r.converged);
    std::multiset<double> ks{double(r.k.x), double(r.k.y), double(r.k.z)};
    const double expected[3] = {std::min(small1, small2), std::max(small1, small2), 1};
    int i = 0;
    // Backward stable: each eigenvalue within 16 eps ||S||_F of S's (S's own rounding is ~2 eps).
    for (double k : ks) CHECK(std::abs(k - expected[i++]) <= 16 * eps * normS);
  }
}

TEST_CASE_TEMPLATE("spectralDecompose: known eigenvalues, both methods, degenerate input", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  Random rnd(13);
  const Mat3<double> v = rnd.rotationMatrix();
  const Mat3<Scalar> s(v * diag3(3, 1, 2) * glm::transpose(v));
  for (SpectralMethod method : {SpectralMethod::jacobi, SpectralMethod::qr}) {
    SpectralOptions options;
    options.method = method;
    const SpectralResult<Scalar> r = spectralDecompose(s, options);
    CHECK(r.converged);
    CHECK(std::abs(glm::determinant(Mat3<double>(r.U)) - 1.0) <= 48 * eps);
    std::multiset<double> ks{double(r.k.x), double(r.k.y), double(r.k.z)};
    const double expected[3] = {1, 2, 3};
    int i = 0;
    // Backward-stable methods: eigenvalues within a few eps ||S||_F (||S||_F = sqrt 14); 16 eps.
    for (double k : ks) CHECK(std::abs(k - expected[i++]) <= 16 * eps * std::sqrt(14.0));
    const Mat3<double> rebuilt = Mat3<double>(r.U) * diag3(r.k.x, r.k.y, r.k.z) * glm::transpose(Mat3<double>(r.U));
    CHECK(frobenius<double>(rebuilt - Mat3<double>(s)) <= 32 * eps * std::sqrt(14.0));
  }
  // Already diagonal: Jacobi does no sweep and returns U = I exactly.
  const SpectralResult<Scalar> d = spectralDecompose(Mat3<Scalar>(diag3(2, 3, 4)));
  CHECK(d.iterations == 0);
  CHECK(d.U == Mat3<Scalar>(Scalar(1)));
  // Non-finite: flagged, finite placeholders.
  Mat3<Scalar> bad(Scalar(1));
  bad[1][0] = bad[0][1] = std::numeric_limits<Scalar>::quiet_NaN();
  const SpectralResult<Scalar> n = spectralDecompose(bad);
  CHECK_FALSE(n.converged);
  CHECK(allFinite(n.U));
  CHECK(allFinite(n.k));
}

TEST_CASE("spectralDecompose: Jacobi sweeps vs QR steps (measured), unshifted QR is slow") {
  // Eigenvalues 2, 3, 4 in a random frame. Unshifted QR's subdiagonal decays like (3/4)^n and
  // (2/3)^n: after 20 steps (3/4)^20 ~ 3e-3, far above the 4 eps ||S|| test, so it cannot converge.
  Random rnd(14);
  const Mat3<double> v = rnd.rotationMatrix();
  const Mat3<double> s = v * diag3(2, 3, 4) * glm::transpose(v);
  const SpectralResult<double> jac = spectralDecompose(s);
  SpectralOptions shifted;
  shifted.method = SpectralMethod::qr;
  const SpectralResult<double> qr = spectralDecompose(s, shifted);
  SpectralOptions unshifted = shifted;
  unshifted.qrShift = false;
  const SpectralResult<double> text = spectralDecompose(s, unshifted);
  CHECK(jac.converged);
  CHECK(jac.iterations <= 6);  // Jacobi is quadratically convergent: 3x3 needs a handful of sweeps
  CHECK(qr.converged);
  CHECK(qr.iterations < 20);
  CHECK_FALSE(text.converged);
  CHECK(text.iterations == 20);
  const std::string line = std::string("eigenvalues (2,3,4), double: Jacobi ") + std::to_string(jac.iterations) + " sweeps, Wilkinson-shifted QR " +
          std::to_string(qr.iterations) + " steps, unshifted QR not converged after " + std::to_string(text.iterations);
  MESSAGE(line);
}

TEST_CASE("snuggleCandidate: 24 distinct proper signed permutations, C_0 = I") {
  std::set<std::string> seen;
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    const Mat3<double> c = snuggleCandidate<double>(i);
    CHECK(glm::determinant(c) == 1.0);
    CHECK(glm::transpose(c) * c == Mat3<double>(1.0));
    const auto perm = snuggleCandidatePermutation(i);
    std::string key;
    for (int j = 0; j < 3; ++j) {
      CHECK(std::abs(c[j][perm[j]]) == 1.0);  // column j is +-e_perm[j]
      for (int r = 0; r < 3; ++r) key += std::to_string(int(c[j][r])) + ",";
    }
    seen.insert(key);
    // Every variant describes the same stretch: (U C) diag(P^T k) (U C)^T = U diag(k) U^T.
    const Mat3<double> u = rotZ(0.4) * rotX(1.1);
    const Vec3<double> k(2, 3, 5);
    const Vec3<double> kp(k[perm[0]], k[perm[1]], k[perm[2]]);
    const Mat3<double> a = u * diag3(k.x, k.y, k.z) * glm::transpose(u);
    const Mat3<double> b = (u * c) * diag3(kp.x, kp.y, kp.z) * glm::transpose(u * c);
    CHECK(frobenius<double>(a - b) <= 64 * test::eps<double>());
  }
  CHECK(seen.size() == 24);
  CHECK(snuggleCandidate<float>(0) == Mat3<float>(1.0f));
}

TEST_CASE_TEMPLATE("kSnuggleCandidates: every C_i is a proper rotation with entries in {-1, 0, 1}, and the data is the matrix",
                   Scalar, float, double) {
  // Exact arithmetic throughout: entries are -1, 0 or 1, so every product and sum below is exact.
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    CAPTURE(i);
    const Mat3<Scalar> c = snuggleCandidate<Scalar>(i);
    const SnuggleCandidateTerms& terms = kSnuggleCandidates[static_cast<std::size_t>(i)];
    int nonZero = 0;
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) {
        const Scalar e = c[col][row];
        CHECK((e == Scalar(-1) || e == Scalar(0) || e == Scalar(1)));
        nonZero += e != Scalar(0);
        // Column j of C_i is sign[j] * e_axis[j]: the data and the matrix say the same.
        CHECK(e == (row == terms.axis[static_cast<std::size_t>(col)] ? Scalar(terms.sign[static_cast<std::size_t>(col)]) : Scalar(0)));
      }
    CHECK(nonZero == 3);
    CHECK(glm::determinant(c) == Scalar(1));  // proper: a rotation, not a mirror
    CHECK(glm::transpose(c) * c == Mat3<Scalar>(Scalar(1)));
    // The axes are a permutation and the accessors agree with the table.
    std::array<int, 3> axis = terms.axis;
    std::sort(axis.begin(), axis.end());
    CHECK(axis == std::array<int, 3>{0, 1, 2});
    CHECK(snuggleCandidatePermutation(i) == terms.axis);
    CHECK(&snuggleCandidateTerms(i) == &terms);
    // i / 4 selects the axis order (the batch kernel relies on it, batch_kernel.inl).
    CHECK(terms.axis == kSnuggleCandidates[static_cast<std::size_t>(i / 4 * 4)].axis);
  }
  // Out of range: the identity, as documented.
  CHECK(snuggleCandidate<Scalar>(-1) == Mat3<Scalar>(Scalar(1)));
  CHECK(snuggleCandidate<Scalar>(kSnuggleCandidateCount) == Mat3<Scalar>(Scalar(1)));
}

TEST_CASE_TEMPLATE("snuggle: closest candidate, deterministic ties, reference frames", Scalar, float, double) {
  // U = Rz(-45 deg): Rz(-45) itself (index 0) and Rz(+45) (order y,x,z) are both 45 deg from I:
  // a tie, which must go to the lowest index, every time.
  const Mat3<Scalar> u(rotZ(-0.7853981633974483));
  const Vec3<Scalar> k(Scalar(2), Scalar(1), Scalar(1));
  const SnuggleResult<Scalar> a = snuggle(u, k);
  const SnuggleResult<Scalar> b = snuggle(u, k);
  CHECK(a.index == 0);
  CHECK(b.index == a.index);
  CHECK(a.k == k);
  // Slightly past 45 degrees the other in-plane candidate is strictly closer and wins, with k swapped.
  const SnuggleResult<Scalar> c = snuggle(Mat3<Scalar>(rotZ(-0.80)), k);
  CHECK(c.index != 0);
  CHECK(c.k == Vec3<Scalar>(Scalar(1), Scalar(2), Scalar(1)));
  CHECK(double(c.candidateAnglesRad[c.index]) == doctest::Approx(0.7853981633974483 * 2 - 0.80).epsilon(1e-5));
  // A reference rotation: the chosen U is the candidate nearest to it, here U C_i itself.
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    const Mat3<Scalar> base(rotZ(0.2) * rotX(0.3));
    const Mat3<Scalar> reference = base * snuggleCandidate<Scalar>(i);
    const SnuggleResult<Scalar> r = snuggle(base, k, reference);
    CHECK(r.index == i);
    CHECK(double(r.candidateAnglesRad[i]) <= 64 * double(test::eps<Scalar>()));
  }
}

namespace {

// snuggle.hpp's rule, written out as the brute force it states: every candidate's trace
// tr(D C_i) = sum_j sign_j D(j, axis_j), D = reference^T U, added in the order j = 0, 1, 2; the first
// whose trace exceeds the best so far by more than kSnuggleTieEps eps wins; NaN never wins.
template <class Scalar> int bruteForceSnuggleIndex(const Mat3<Scalar>& u, const Mat3<Scalar>& reference) {
  const Mat3<Scalar> d = glm::transpose(reference) * u;
  const Scalar tol = Scalar(detail::kSnuggleTieEps) * std::numeric_limits<Scalar>::epsilon();
  int best = 0;
  Scalar bestTrace = std::numeric_limits<Scalar>::quiet_NaN();
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    const SnuggleCandidateTerms& t = kSnuggleCandidates[static_cast<std::size_t>(i)];
    const Scalar trace = (Scalar(t.sign[0]) * d[t.axis[0]][0] + Scalar(t.sign[1]) * d[t.axis[1]][1]) +
                         Scalar(t.sign[2]) * d[t.axis[2]][2];
    if (std::isnan(trace)) continue;
    if (std::isnan(bestTrace) || trace > bestTrace + tol) {
      best = i;
      bestTrace = trace;
    }
  }
  return best;
}

}  // namespace

TEST_CASE_TEMPLATE("snuggle: picks what the stated rule over all 24 traces picks, on property data and on ties", Scalar, float, double) {
  const double eps = double(std::numeric_limits<Scalar>::epsilon());
  Random rnd(sizeof(Scalar) == 4 ? 4242 : 4243);
  int checked = 0;
  const auto check = [&](const Mat3<Scalar>& u, const Mat3<Scalar>& reference) {
    const SnuggleResult<Scalar> r = snuggle(u, Vec3<Scalar>(Scalar(1), Scalar(2), Scalar(3)), reference,
                                            SnuggleAngles::chosen);
    const int expected = bruteForceSnuggleIndex(u, reference);
    CHECK(r.index == expected);
    ++checked;
  };
  // The property tests' data: eigenvectors of random stretches (distinct, nearly repeated and
  // exactly repeated eigenvalues), against I, a random rotation, and a candidate of U itself.
  for (int i = 0; i < 20000; ++i) {
    const Mat3<double> r = rnd.rotationMatrix();
    const double k0 = rnd.logUniform(0.1, 10);
    const double k1 = i % 5 == 0 ? k0 : (i % 5 == 1 ? k0 * (1 + 64 * eps) : rnd.logUniform(0.1, 10));
    const Mat3<Scalar> stretch(r * diag3(k0, k1, rnd.logUniform(0.1, 10)) * glm::transpose(r));
    const SpectralResult<Scalar> e = spectralDecompose(stretch);
    check(e.U, Mat3<Scalar>(Scalar(1)));
    check(e.U, Mat3<Scalar>(rnd.rotationMatrix()));
    check(e.U, e.U * snuggleCandidate<Scalar>(rnd.integer(0, kSnuggleCandidateCount - 1)));
  }
  // Exact and near ties: rotations by 45, 90, 120 and 180 degrees about the axes and diagonals, and
  // 45 degrees +- a few eps (inside and outside the tie tolerance), each relabelled by every candidate.
  const std::array<Vec3<double>, 5> axes{Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0), Vec3<double>(0, 0, 1),
                                         glm::normalize(Vec3<double>(1, 1, 1)), glm::normalize(Vec3<double>(1, -1, 0))};
  for (const Vec3<double>& axis : axes)
    for (double angle : {M_PI / 4, M_PI / 2, 2 * M_PI / 3, M_PI}) {
      for (int ulps : {0, 1, 3, 8, 20, 64, -1, -3, -8, -20, -64}) {
        const Mat3<Scalar> u(glm::mat3_cast(glm::angleAxis(angle * (1 + ulps * eps), axis)));
        for (int c = 0; c < kSnuggleCandidateCount; ++c) check(u * snuggleCandidate<Scalar>(c), Mat3<Scalar>(Scalar(1)));
      }
    }
  // Non-finite U: NaN traces never win, as in the brute force.
  Mat3<Scalar> nanU(Scalar(1));
  nanU[1][2] = std::numeric_limits<Scalar>::quiet_NaN();
  check(nanU, Mat3<Scalar>(Scalar(1)));
  MESSAGE(checked << " snuggle choices equal to the brute force");
}

TEST_CASE_TEMPLATE("polarDecompose: iteration counts plain vs scaled (measured) and iterates", Scalar, float, double) {
  // Representative: rotation x scales (5, 0.5, 2) x shear. Near-singular: one scale 1e-6.
  const Mat3<double> base = rotZ(0.5) * rotX(0.35);
  Mat3<double> shear(1.0);
  shear[1][0] = 0.3;
  shear[2][1] = -0.2;
  const Mat3<Scalar> x(base * diag3(5, 0.5, 2) * shear);
  const Mat3<Scalar> xs(base * diag3(5, 1e-6, 2) * shear);
  PolarOptions plain;
  plain.method = PolarMethod::newton;
  plain.keepIterates = true;
  const PolarResult<Scalar> p = polarDecompose(x, plain);
  const PolarResult<Scalar> s = polarDecompose(x);
  const PolarResult<Scalar> pSing = polarDecompose(xs, plain);
  const PolarResult<Scalar> sSing = polarDecompose(xs);
  CHECK(p.converged);
  CHECK(s.converged);
  CHECK(s.iterations <= p.iterations);
  // Kenney & Laub / Higham: Frobenius-scaled Newton needs <= ~9 steps for kappa up to 1/eps.
  CHECK(s.iterations <= 9);
  // Plain Newton on s = 1e-6: s -> (s + 1/s)/2 ~ 5e5, then it only halves: >= log2(5e5) ~ 19 steps
  // before the quadratic phase, so the text's cap of 20 is not enough.
  if (sizeof(Scalar) == 8) {
    CHECK_FALSE(pSing.converged);
    CHECK((pSing.status == DecomposeStatus::not_converged));
    CHECK(allFinite(pSing.Q));
    CHECK((sSing.status == DecomposeStatus::ok));
    CHECK(sSing.iterations <= 9);
  } else {
    // In float, 1e-6 against 5 is below the rank threshold (rcond <= 8 eps_float ~ 1e-6): both
    // methods take the rank-deficient path.
    CHECK((pSing.status == DecomposeStatus::singular));
    CHECK((sSing.status == DecomposeStatus::singular));
  }
  // keepIterates: Q_0 = X .. Q_n = Q, with a step norm per step, shrinking quadratically at the end.
  REQUIRE(p.iterates.size() == std::size_t(p.iterations) + 1);
  REQUIRE(p.stepNorms.size() == std::size_t(p.iterations));
  CHECK(p.iterates.front() == x);
  CHECK(p.iterates.back() == p.Q);
  CHECK(p.stepNorms.back() <= p.stepNorms[p.stepNorms.size() - 2]);
  CHECK(s.iterates.empty());
  const std::string line = std::string(sizeof(Scalar) == 4 ? "float" : "double") + " polar iterations: plain " +
          std::to_string(p.iterations) + ", scaled " + std::to_string(s.iterations) + "; near-singular plain " +
          (pSing.converged ? std::to_string(pSing.iterations) : std::string(">20 (not converged)")) + ", scaled " +
          std::to_string(sSing.iterations) + " (" + std::string(toString(sSing.status)) + ")";
  MESSAGE(line);
}

TEST_CASE_TEMPLATE("polarDecompose: degenerate input", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  // Rank 2 and rank 1: singular, finite, Q orthogonal and proper, S symmetric PSD, Q S = X.
  Random rnd(15);
  Mat3<double> rank1(0.0);
  rank1[0] = Vec3<double>(1, 2, 2) * 3.0;
  rank1[2] = Vec3<double>(1, 2, 2) * -1.0;
  for (const Mat3<double>& xd : {rnd.rotationMatrix() * diag3(2, 3, 0) * rnd.rotationMatrix(), rank1, diag3(-2, 0, 0)}) {
    const Mat3<Scalar> x(xd);
    const PolarResult<Scalar> p = polarDecompose(x);
    CHECK((p.status == DecomposeStatus::singular));
    CHECK(allFinite(p.Q));
    CHECK(allFinite(p.S));
    const Mat3<double> q(p.Q), s(p.S);
    CHECK(frobenius<double>(glm::transpose(q) * q - Mat3<double>(1.0)) <= 32 * eps);
    CHECK(glm::determinant(q) == doctest::Approx(1.0).epsilon(48 * eps));
    CHECK(p.S == glm::transpose(p.S));
    CHECK(frobenius<double>(q * s - Mat3<double>(x)) <= 64 * eps * frobenius<double>(Mat3<double>(x)));
    const SpectralResult<double> e = spectralDecompose(s);
    CHECK(std::min({e.k.x, e.k.y, e.k.z}) >= -16 * eps * frobenius<double>(Mat3<double>(x)));
  }
  const PolarResult<Scalar> zero = polarDecompose(Mat3<Scalar>(Scalar(0)));
  CHECK((zero.status == DecomposeStatus::singular));
  CHECK(zero.Q == Mat3<Scalar>(Scalar(1)));
  CHECK(zero.S == Mat3<Scalar>(Scalar(0)));
  Mat3<Scalar> inf(Scalar(1));
  inf[2][1] = std::numeric_limits<Scalar>::infinity();
  const PolarResult<Scalar> bad = polarDecompose(inf);
  CHECK((bad.status == DecomposeStatus::not_finite));
  CHECK(bad.Q == Mat3<Scalar>(Scalar(1)));
  CHECK(bad.S == Mat3<Scalar>(Scalar(1)));
}
