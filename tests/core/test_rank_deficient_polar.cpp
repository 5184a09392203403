// Unit and seeded property tests of polar.hpp's Phase 3 (core/decompose/rank_deficient_polar.*): the
// one-sided Jacobi SVD and the rank-deficient polar construction built on it (issue 7). Every check
// is against quantities recomputed here in long double from the exact input.
#include "test_decompose_helpers.hpp"

#include "decompose/polar.hpp"
#include "decompose/detail/rank_deficient_polar.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace skewlab;
using namespace skewlab::test;
using skewlab::detail::kOneSidedJacobiMaxSweeps;
using skewlab::detail::oneSidedJacobiSvd;
using skewlab::detail::rankDeficientPolar;

namespace {

using LD = long double;

template <class Scalar> Mat3<LD> ld(const Mat3<Scalar>& m) {
  Mat3<LD> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = LD(m[c][r]);
  return out;
}

LD lengthLd(const Vec3<LD>& v) { return std::sqrt(glm::dot(v, v)); }

// Smallest eigenvalue of a symmetric 3x3 by cyclic two-sided Jacobi in long double (Golub & Van Loan,
// 8.5.2), run to 30 sweeps (convergence is quadratic; 30 is far past the rounding floor): absolute
// error ~1e-19 ||A|| even for clustered eigenvalues, where the trigonometric closed form loses half
// the digits. Written here, independent of core's spectralDecompose.
LD minEigenvalue(Mat3<LD> a) {
  for (int sweep = 0; sweep < 30; ++sweep)
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[q][p] == 0) continue;
        const LD theta = (a[q][q] - a[p][p]) / (2 * a[q][p]);
        const LD t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(1 + theta * theta));
        const LD c = 1 / std::sqrt(1 + t * t), sn = c * t;
        Mat3<LD> j(1.0L);  // a <- J^T a J with J the rotation in the (p, q) plane
        j[p][p] = c;
        j[q][q] = c;
        j[q][p] = sn;
        j[p][q] = -sn;
        a = glm::transpose(j) * a * j;
      }
  return std::min({a[0][0], a[1][1], a[2][2]});
}

// The largest |x_ij| brought into [0.5, 1) by a power of two (exact), as oneSidedJacobiSvd requires.
template <class Scalar> Mat3<Scalar> normalised(const Mat3<Scalar>& x) {
  Scalar big = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) big = std::max(big, std::abs(x[c][r]));
  int e = 0;
  (void)std::frexp(big, &e);
  Mat3<Scalar> out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = std::ldexp(x[c][r], -e);
  return out;
}

// A sample with known singular values s (descending, s_1 = 1): X = R1 diag(s) R2 (optionally mirrored).
struct Case {
  Mat3<double> x;
  Vec3<double> s;
};

// Families whose singular values spread from 1 down to 0, through every gap the rank-deficient path
// can see; the third singular value is below the drop threshold (8 eps s_1) in both types.
std::vector<std::function<Case(Random&, int)>> spreadFamilies() {
  std::vector<std::function<Case(Random&, int)>> f;
  // (1, s2, 0), s2 = 1e-12 .. 1: the case the X^T X construction got wrong by ~eps / s2.
  f.push_back([](Random& r, int i) {
    const double s2 = std::pow(10.0, r.uniform(-12, 0));
    const Mat3<double> mirror = i % 2 ? diag3(1, 1, -1) : Mat3<double>(1.0);
    return Case{r.rotationMatrix() * diag3(1, s2, 0) * mirror * r.rotationMatrix(), {1, s2, 0}};
  });
  // (1, s2, s3) with s3 = 1e-20 .. 3e-16 (below the threshold, 8 eps ~ 1.8e-15 in double) and s2 anywhere above it.
  f.push_back([](Random& r, int i) {
    const double s2 = std::pow(10.0, r.uniform(-5, 0)), s3 = std::pow(10.0, r.uniform(-20, -15.5));
    const Mat3<double> mirror = i % 2 ? diag3(-1, 1, 1) : Mat3<double>(1.0);
    return Case{r.rotationMatrix() * diag3(1, s2, s3) * mirror * r.rotationMatrix(), {1, s2, s3}};
  });
  // Rank 1: (1, 0, 0) and (1, tiny, tiny).
  f.push_back([](Random& r, int i) {
    const double t = i % 2 ? 0.0 : std::pow(10.0, r.uniform(-30, -16));
    return Case{r.rotationMatrix() * diag3(1, t, t * 0.5) * r.rotationMatrix(), {1, t, t * 0.5}};
  });
  // Repeated singular values (1, 1, 0): any orthonormal pair spans the range.
  f.push_back([](Random& r, int) { return Case{r.rotationMatrix() * diag3(1, 1, 0) * r.rotationMatrix(), {1, 1, 0}}; });
  return f;
}

struct Worst {
  double reconstruction = 0, orthogonality = 0, negativeS = 0, sigma = 0, colOrth = 0, xvMinusW = 0;
  int sweeps = 0;
};

template <class Scalar> void checkSvd(const Mat3<Scalar>& x, const Vec3<double>& s, double scale, Worst& worst) {
  const LD eps = test::eps<Scalar>();
  const Mat3<Scalar> xn = normalised(x);
  const auto svd = oneSidedJacobiSvd(xn);
  CHECK(svd.converged);
  CHECK(svd.sweeps <= kOneSidedJacobiMaxSweeps);
  worst.sweeps = std::max(worst.sweeps, svd.sweeps);
  const Mat3<LD> v = ld(svd.V), w = ld(svd.W), a = ld(xn);
  // V is a product of rotations, each orthogonal to ~eps per entry; <= 3 x 6 of them: 32 eps.
  const LD orth = frobenius(glm::transpose(v) * v - Mat3<LD>(1.0L));
  CHECK(orth <= 32 * eps);
  worst.orthogonality = std::max(worst.orthogonality, double(orth / eps));
  // W = X V up to the rotations' rounding: each rotation changes its two columns by ~2 eps of their
  // size; over <= 18 rotations (errors add as a random walk, ~sqrt(18) x 2 eps) 32 eps covers it.
  const LD xv = frobenius(a * v - w) / frobenius(a);
  CHECK(xv <= 32 * eps);
  worst.xvMinusW = std::max(worst.xvMinusW, double(xv / eps));
  // The columns passed the stopping test |w_i . w_j| <= 8 eps |w_i| |w_j| as computed; the computed dot
  // itself errs by <= 3 eps |w_i| |w_j|, so in exact arithmetic they are orthogonal to 11 eps.
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const LD ni = lengthLd(w[i]), nj = lengthLd(w[j]);
      if (ni == 0 || nj == 0) continue;
      const LD c = std::abs(glm::dot(w[i], w[j])) / (ni * nj);
      CHECK(c <= 11 * eps);
      worst.colOrth = std::max(worst.colOrth, double(c / eps));
    }
  // Descending, equal to the column norms, and equal to the construction's singular values to
  // O(eps) s_1: the sample X = R1 diag(s) R2 itself carries ~3 eps ||X|| of rounding (two products),
  // the backward error of W = (X + E) V above adds ~32 eps; singular values move by at most ||E||_2
  // (Weyl): 64 eps s_1.
  CHECK(svd.sigma[0] >= svd.sigma[1]);
  CHECK(svd.sigma[1] >= svd.sigma[2]);
  for (int i = 0; i < 3; ++i) {
    // sigma_i is |w_i| computed in Scalar: 4 eps of sigma_1 (a dropped column's squared norm may be
    // subnormal in float, so relative to itself it can be far less accurate; it is negligible anyway).
    CHECK(std::abs(LD(svd.sigma[i]) - lengthLd(w[i])) <= 4 * eps * LD(svd.sigma[0]));
    const LD err = std::abs(LD(svd.sigma[i]) - LD(s[i]) * scale) / (LD(s[0]) * scale);
    CHECK(err <= 64 * eps);
    worst.sigma = std::max(worst.sigma, double(err / eps));
  }
}

// Q S = X, Q a rotation, S symmetric and PSD up to the dropped singular values.
template <class Scalar> void checkPolar(const Mat3<Scalar>& x, Worst& worst) {
  const LD eps = test::eps<Scalar>();
  const PolarResult<Scalar> p = rankDeficientPolar(x);
  CHECK((p.status == DecomposeStatus::singular));
  CHECK(p.converged);
  CHECK(p.iterations == 0);
  const Mat3<LD> q = ld(p.Q), s = ld(p.S), xl = ld(x);
  const LD normX = frobenius(xl);
  // Q: U (Gram-Schmidt and a cross product of unit vectors, ~2 eps) times V^T (<= 32 eps above): 32 eps.
  const LD orth = frobenius(glm::transpose(q) * q - Mat3<LD>(1.0L));
  CHECK(orth <= 32 * eps);
  CHECK(std::abs(glm::determinant(q) - 1) <= 48 * eps);  // det of an orthogonal-to-d matrix: 1 +- 1.5 d
  CHECK(frobenius(s - glm::transpose(s)) == 0);  // sym() is exactly symmetric
  // Reconstruction: X - Q S = Q skew(Q^T X) (S = sym(Q^T X)), whose entries are (a) a dropped
  // singular value (<= 8 eps s_1; here the construction's 0 or tiny s3 plus the sample's ~3 eps
  // rounding), (b) the columns' non-orthogonality (<= 11 eps, above), (c) W's backward error
  // (<= 32 eps above, <= 2.3 eps seen), (d) the rounding of Q^T X (3 eps). With ||X||_F >= s_1: 32 eps is
  // (a) + (b) + a few eps, and (c) at its measured size; see the printed worst case.
  const LD recon = frobenius(xl - q * s) / normX;
  CHECK(recon <= 32 * eps);
  worst.reconstruction = std::max(worst.reconstruction, double(recon / eps));
  // PSD: S's eigenvalues are ~sigma_1, ~sigma_2 and ~u_3 . w_3 (|.| <= sigma_3), the last negative
  // for a mirrored X, and |sigma_3| is the sample's dropped value (<= ~2 eps s_1 here) plus its
  // rounding (~3 eps); each eigenvalue also moves by ||skew||-sized terms (the reconstruction above).
  // 16 eps ||X||_F covers sigma_3 <= 8 eps s_1 (the drop threshold) with a 2x margin.
  const LD minEig = minEigenvalue(s);
  CHECK(minEig >= -16 * eps * normX);
  worst.negativeS = std::max(worst.negativeS, double(-std::min(minEig, LD(0)) / (eps * normX)));
}

template <class Scalar> const char* typeName() { return sizeof(Scalar) == 4 ? "float" : "double"; }

}  // namespace

TEST_CASE_TEMPLATE("rank-deficient polar: one-sided Jacobi SVD and Q S = X for spread singular values", Scalar, float,
                   double) {
  Random rnd(sizeof(Scalar) == 4 ? 9101 : 9102);
  const auto families = spreadFamilies();
  for (std::size_t f = 0; f < families.size(); ++f) {
    Worst worst;
    for (int i = 0; i < 3000; ++i) {
      const Case c = families[f](rnd, i);
      // Scales far from 1 (power of two, so the singular values are exact multiples): 2^-100 .. 2^100
      // in double, 2^-60 .. 2^60 in float.
      const int e = int(rnd.uniform(-1, 1) * (sizeof(Scalar) == 4 ? 60 : 100));
      const double scale = std::ldexp(1.0, e);
      const Mat3<Scalar> x(c.x * scale);
      // The SVD sees the normalised matrix; its singular values are those of x times 2^-ex.
      Scalar big = 0;
      for (int col = 0; col < 3; ++col)
        for (int r = 0; r < 3; ++r) big = std::max(big, std::abs(x[col][r]));
      int ex = 0;
      (void)std::frexp(big, &ex);
      checkSvd(x, c.s, std::ldexp(scale, -ex), worst);
      checkPolar(x, worst);
    }
    MESSAGE(std::string(typeName<Scalar>()) << " family " << f << ": max sweeps " << worst.sweeps << ", worst / eps: Q S vs X "
                               << worst.reconstruction << ", V^T V - I " << worst.orthogonality << ", X V - W "
                               << worst.xvMinusW << ", column cosines " << worst.colOrth << ", sigma "
                               << worst.sigma << ", -min eig S / ||X|| " << worst.negativeS);
    // kOneSidedJacobiMaxSweeps claims a >= 2x margin over what any input needs.
    CHECK(2 * worst.sweeps <= kOneSidedJacobiMaxSweeps);
  }
}

TEST_CASE_TEMPLATE("rank-deficient polar: X = 0, exact ranks, scale invariance", Scalar, float, double) {
  const LD eps = test::eps<Scalar>();
  {  // X == 0: Q = I, S = 0.
    const PolarResult<Scalar> p = rankDeficientPolar(Mat3<Scalar>(Scalar(0)));
    CHECK((p.status == DecomposeStatus::singular));
    CHECK(p.Q == Mat3<Scalar>(Scalar(1)));
    CHECK(p.S == Mat3<Scalar>(Scalar(0)));
    const auto svd = oneSidedJacobiSvd(Mat3<Scalar>(Scalar(0)));
    CHECK(svd.converged);
    CHECK(svd.sweeps == 1);
    CHECK(svd.V == Mat3<Scalar>(Scalar(1)));
    CHECK(svd.sigma == Vec3<Scalar>(Scalar(0)));
  }
  {  // Exact rank 1, u v^T with integer vectors: S = |u| v v^T / |v|, so Q maps v / |v| to u / |u|.
    const Vec3<Scalar> u(2, -1, 2), v(1, 2, 2);  // |u| = |v| = 3
    const Mat3<Scalar> x = glm::outerProduct(u, v);
    const PolarResult<Scalar> p = rankDeficientPolar(x);
    const Mat3<LD> q = ld(p.Q), s = ld(p.S);
    // Q v/|v| = u/|u| to the construction's few eps (normalising, two products): 8 eps per entry.
    const Vec3<LD> qv = q * (Vec3<LD>(v) / LD(3)) - Vec3<LD>(u) / LD(3);
    CHECK(lengthLd(qv) <= 8 * eps);
    CHECK(frobenius(ld(x) - q * s) <= 32 * eps * frobenius(ld(x)));
    CHECK(std::abs(glm::determinant(q) - 1) <= 48 * eps);
  }
  {  // Q does not depend on the scale: a power-of-two multiple gives bit-identical Q (normalisation is exact).
    Random rnd(9103);
    for (int i = 0; i < 200; ++i) {
      const Mat3<Scalar> x(rnd.rotationMatrix() * diag3(1, rnd.uniform(0, 1), 0) * rnd.rotationMatrix());
      const int e = sizeof(Scalar) == 4 ? 40 : 400;
      const Mat3<Scalar> big(Mat3<double>(x) * std::ldexp(1.0, e / 2));
      const Mat3<Scalar> tiny(Mat3<double>(x) * std::ldexp(1.0, -e));  // normal in both types
      CHECK(rankDeficientPolar(big).Q == rankDeficientPolar(x).Q);
      CHECK(rankDeficientPolar(tiny).Q == rankDeficientPolar(x).Q);
    }
  }
}

TEST_CASE_TEMPLATE("rank-deficient polar: columns of wildly different size (zeta past 1/eps)", Scalar, float, double) {
  // A unit column and a tiny one at 45 degrees to it: zeta = (beta - alpha) / (2 gamma) ~ -1 / tiny is
  // far beyond 1 / eps, where t = 1 / (2 zeta) is used (zeta^2 would overflow in float for tiny = 2^-70).
  const LD eps = test::eps<Scalar>();
  for (int e : {20, 40, 70, 100, sizeof(Scalar) == 4 ? 120 : 500}) {
    const Scalar tiny = std::ldexp(Scalar(1), -e);
    Mat3<Scalar> x(Scalar(0));
    x[0] = Vec3<Scalar>(Scalar(0.75), Scalar(0), Scalar(0));
    x[1] = Vec3<Scalar>(tiny, tiny, Scalar(0));
    const auto svd = oneSidedJacobiSvd(x);
    CHECK(svd.converged);
    CHECK(2 * svd.sweeps <= kOneSidedJacobiMaxSweeps);
    // The tiny column left orthogonal to the big one (when its square is representable) and W = X V.
    const Mat3<LD> w = ld(svd.W);
    if (lengthLd(w[1]) > 0) CHECK(std::abs(glm::dot(w[0], w[1])) <= 11 * eps * lengthLd(w[0]) * lengthLd(w[1]));
    CHECK(frobenius(ld(x) * ld(svd.V) - w) <= 32 * eps * frobenius(ld(x)));
    const PolarResult<Scalar> p = rankDeficientPolar(x);
    CHECK(frobenius(ld(x) - ld(p.Q) * ld(p.S)) <= 32 * eps * frobenius(ld(x)));
  }
}

TEST_CASE_TEMPLATE("rank-deficient polar: a third singular value above 8 eps s_1 keeps the hand", Scalar, float, double) {
  // X = R1 diag(1, s2, s3) mirror R2 with s3 = 64 eps (8x the drop threshold): u_3 follows w_3, so
  // det Q = sign det X and S is PSD; with s3 = eps (dropped) det Q = +1 and S has ~ -eps.
  const LD eps = test::eps<Scalar>();
  Random rnd(sizeof(Scalar) == 4 ? 9105 : 9106);
  for (int i = 0; i < 500; ++i) {
    const double s2 = std::pow(10.0, rnd.uniform(-4, 0));
    const bool mirrored = i % 2 == 1;
    const Mat3<double> mirror = mirrored ? diag3(1, 1, -1) : Mat3<double>(1.0);
    const Mat3<double> r1 = rnd.rotationMatrix(), r2 = rnd.rotationMatrix();
    {
      const Mat3<Scalar> x(r1 * diag3(1, s2, 64 * double(eps)) * mirror * r2);
      const PolarResult<Scalar> p = rankDeficientPolar(x);
      const Mat3<LD> q = ld(p.Q), s = ld(p.S);
      CHECK(std::abs(glm::determinant(q) - (mirrored ? -1 : 1)) <= 48 * eps);  // as in checkPolar
      // S's eigenvalues are s_i up to O(eps): the smallest is 64 eps minus the sample's rounding
      // (~3 eps) and the construction's (<= 16 eps, checkPolar's budget), so >= 32 eps > 0.
      CHECK(minEigenvalue(s) >= 32 * eps);  // s_1 = 1
      CHECK(frobenius(ld(x) - q * s) <= 32 * eps * frobenius(ld(x)));
    }
    {
      const Mat3<Scalar> x(r1 * diag3(1, s2, double(eps)) * mirror * r2);
      const PolarResult<Scalar> p = rankDeficientPolar(x);
      CHECK(std::abs(glm::determinant(ld(p.Q)) - 1) <= 48 * eps);
      CHECK(minEigenvalue(ld(p.S)) >= -16 * eps * frobenius(ld(x)));  // checkPolar's PSD budget
    }
  }
}

TEST_CASE("rank-deficient polar: polarDecompose routes a numerically rank-2 X here (status singular)") {
  // rcond of diag(1, 1e-6, 0) rotated is ~1e-16 / 1e-6 <= 8 eps: Phase 1 sends it to Phase 3.
  Random rnd(9104);
  const Mat3<double> x = rnd.rotationMatrix() * diag3(1, 1e-6, 0) * rnd.rotationMatrix();
  const PolarResult<double> p = polarDecompose(x);
  CHECK((p.status == DecomposeStatus::singular));
  const PolarResult<double> direct = rankDeficientPolar(x);
  CHECK(p.Q == direct.Q);
  CHECK(p.S == direct.S);
  CHECK(frobenius(ld(x) - ld(p.Q) * ld(p.S)) <= 32 * test::eps<double>() * frobenius(ld(x)));  // budget as above
}
