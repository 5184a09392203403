// Known values and degenerate families of affineDecompose, and temporal snuggle continuity.
#include "test_decompose_helpers.hpp"

#include "decompose/affine.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <set>

using namespace skewlab;
using namespace skewlab::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

template <class Scalar> Mat4<Scalar> affine(const Mat3<double>& linear, const Vec3<double>& t) {
  Mat4<double> m(linear);
  m[3] = Vec4<double>(t, 1.0);
  return Mat4<Scalar>(m);
}

// Invariants every non-not_finite result must satisfy, with the reconstruction measured against the
// stored input; `absoluteFloor` covers inputs whose products land in the denormal range.
template <class Scalar> void checkInvariants(const AffineDecomposition<Scalar>& d, const Mat4<Scalar>& m,
                                             double absoluteFloor = 0) {
  const double eps = double(test::eps<Scalar>());
  REQUIRE(allFinite(d.X));
  CHECK(allFinite(d.R));
  CHECK(allFinite(d.U));
  CHECK(allFinite(d.k));
  CHECK(allFinite(d.S));
  const Mat3<double> r(d.R), u(d.U), I(1.0);
  // As in the property tests: orthogonal to 32 eps, det within 48 eps, reconstruction 64 eps.
  CHECK(frobenius<double>(glm::transpose(r) * r - I) <= 32 * eps);
  CHECK(frobenius<double>(glm::transpose(u) * u - I) <= 32 * eps);
  CHECK(glm::determinant(r) == doctest::Approx(1.0).epsilon(48 * eps));
  CHECK(glm::determinant(u) == doctest::Approx(1.0).epsilon(48 * eps));
  const Mat4<double> rebuilt(recompose(d));
  CHECK(frobenius<double>(rebuilt - Mat4<double>(m)) <= 64 * eps * frobenius<double>(Mat3<double>(d.X)) + absoluteFloor);
  const double scale = frobenius<double>(Mat3<double>(d.X));
  CHECK(std::min({double(d.k.x), double(d.k.y), double(d.k.z)}) >= -16 * eps * scale - absoluteFloor);
}

}  // namespace

TEST_CASE_TEMPLATE("affineDecompose: T(1,2,3) Rz(30) S(2,3,4) gives its parts back", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  const Mat4<Scalar> m = affine<Scalar>(rotZ(kPi / 6) * diag3(2, 3, 4), {1, 2, 3});
  const AffineDecomposition<Scalar> d = affineDecompose(m);
  CHECK((d.status == DecomposeStatus::ok));
  checkInvariants(d, m);
  CHECK(d.t == Vec3<Scalar>(Scalar(1), Scalar(2), Scalar(3)));
  CHECK(d.f == Scalar(1));
  // The parts are recovered to the accuracy of the input's own rounding (a few eps; 16 eps x scale).
  CHECK(frobenius<double>(Mat3<double>(d.R) - rotZ(kPi / 6)) <= 16 * eps);
  CHECK(frobenius<double>(Mat3<double>(d.U) - Mat3<double>(1.0)) <= 16 * eps);
  CHECK(d.snuggleIndex == 0);
  CHECK(double(d.k.x) == doctest::Approx(2).epsilon(16 * eps));
  CHECK(double(d.k.y) == doctest::Approx(3).epsilon(16 * eps));
  CHECK(double(d.k.z) == doctest::Approx(4).epsilon(16 * eps));
  // No shear: the shear-free rebuild is M itself.
  CHECK(frobenius<double>(Mat4<double>(recomposeShearFree(d)) - Mat4<double>(m)) <= 64 * eps * 5);
  const ShoemakeParts<Scalar> s = toShoemake(d);
  const Quat<double> expected = glm::angleAxis(kPi / 6, Vec3<double>(0, 0, 1));
  CHECK(std::abs(std::abs(glm::dot(Quat<double>(s.q), expected)) - 1.0) <= 16 * eps);
  CHECK(std::abs(std::abs(double(s.u.w)) - 1.0) <= 16 * eps);
  CHECK(s.k == d.k);
  CHECK(s.f == Scalar(1));
}

TEST_CASE_TEMPLATE("affineDecompose: the mirror S(-1,1,1) Rz(30)", Scalar, float, double) {
  // X = diag(-1,1,1) Rz(30) is orthogonal with det -1: Q = X, S = I, f = -1 and
  // R = -Q = diag(1,-1,-1) Rz(30) = Rx(180) Rz(30), a half-turn (trace -1), about the axis
  // (cos 75, sin 75, 0)... rather than guess the axis, check R against the product directly.
  const double eps = double(test::eps<Scalar>());
  const Mat3<double> x = diag3(-1, 1, 1) * rotZ(kPi / 6);
  const Mat4<Scalar> m = affine<Scalar>(x, {0, 0, 0});
  const AffineDecomposition<Scalar> d = affineDecompose(m);
  CHECK((d.status == DecomposeStatus::ok));
  checkInvariants(d, m);
  CHECK(d.f == Scalar(-1));
  CHECK(d.F == Mat3<Scalar>(Scalar(-1)));
  const Mat3<double> expectedR = rotX(kPi) * rotZ(kPi / 6);
  CHECK(frobenius<double>(Mat3<double>(d.R) - expectedR) <= 16 * eps);
  CHECK(angleByTrace(Mat3<double>(d.R)) == doctest::Approx(kPi).epsilon(1e-3));
  // Repeated eigenvalue (1,1,1): U is the identity-closest candidate, i.e. I, and k = 1.
  CHECK(d.snuggleIndex == 0);
  CHECK(frobenius<double>(Mat3<double>(d.U) - Mat3<double>(1.0)) <= 16 * eps);
  CHECK(frobenius<double>(Mat3<double>(diag3(d.k.x, d.k.y, d.k.z)) - Mat3<double>(1.0)) <= 16 * eps);
  CHECK(frobenius<double>(Mat4<double>(recomposeShearFree(d)) - Mat4<double>(m)) <= 64 * eps);
}

TEST_CASE_TEMPLATE("affineDecompose: degenerate families keep their status and finite parts", Scalar, float,
                   double) {
  const double eps = double(test::eps<Scalar>());
  Random rnd(21);
  const Vec3<double> t(4, 5, 6);

  SUBCASE("rank 2") {
    const Mat4<Scalar> m = affine<Scalar>(rnd.rotationMatrix() * diag3(2, 3, 0) * rnd.rotationMatrix(), t);
    const AffineDecomposition<Scalar> d = affineDecompose(m);
    CHECK((d.status == DecomposeStatus::singular));
    checkInvariants(d, m);
    std::multiset<double> ks{double(d.k.x), double(d.k.y), double(d.k.z)};
    const double expected[3] = {0, 2, 3};
    int i = 0;
    for (double k : ks) CHECK(std::abs(k - expected[i++]) <= 16 * eps * std::sqrt(13.0));
  }
  SUBCASE("rank 1") {
    Mat3<double> x(0.0);
    x[0] = Vec3<double>(1, -2, 2);
    x[1] = Vec3<double>(1, -2, 2) * 0.5;
    const Mat4<Scalar> m = affine<Scalar>(x, t);
    const AffineDecomposition<Scalar> d = affineDecompose(m);
    CHECK((d.status == DecomposeStatus::singular));
    checkInvariants(d, m);
  }
  SUBCASE("zero linear part") {
    const Mat4<Scalar> m = affine<Scalar>(Mat3<double>(0.0), t);
    const AffineDecomposition<Scalar> d = affineDecompose(m);
    CHECK((d.status == DecomposeStatus::singular));
    checkInvariants(d, m);
    CHECK(d.t == Vec3<Scalar>(t));
    CHECK(d.k == Vec3<Scalar>(Scalar(0)));
    CHECK(d.R == Mat3<Scalar>(Scalar(1)));
  }
  SUBCASE("scales 1e-30 and 1e30") {
    for (double magnitude : {1e-30, 1e30}) {
      const Mat3<double> rot = rnd.rotationMatrix();
      const Mat4<Scalar> m = affine<Scalar>(rot * diag3(1, 2, 3) * magnitude, t);
      const AffineDecomposition<Scalar> d = affineDecompose(m);
      CHECK((d.status == DecomposeStatus::ok));
      checkInvariants(d, m);
      CHECK(frobenius<double>(Mat3<double>(d.R) - rot) <= 32 * eps);
      std::multiset<double> ks{double(d.k.x) / magnitude, double(d.k.y) / magnitude, double(d.k.z) / magnitude};
      int i = 1;
      for (double k : ks) CHECK(k == doctest::Approx(double(i++)).epsilon(16 * eps));
    }
  }
  SUBCASE("denormals") {
    // Entries ~ 4 denorm_min-spacings apart lose precision in the input itself; the decomposition
    // (on the exactly rescaled matrix) stays eps-accurate, and the recomposition lands back in the
    // denormal range, which costs ~ one denorm_min per entry: absolute floor 16 denorm_min.
    const Scalar tiny = std::numeric_limits<Scalar>::denorm_min() * Scalar(1 << 20);  // ~1e-39 / ~5e-318
    const Mat3<double> rot = rnd.rotationMatrix();
    const Mat4<Scalar> m = affine<Scalar>(rot * diag3(1, 2, 3) * double(tiny), t);
    const AffineDecomposition<Scalar> d = affineDecompose(m);
    CHECK((d.status != DecomposeStatus::not_finite));
    checkInvariants(d, m, 16 * double(std::numeric_limits<Scalar>::denorm_min()));
  }
  SUBCASE("NaN and Inf") {
    for (Scalar bad : {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::infinity()}) {
      for (int slot : {0, 5, 13}) {  // linear part and translation
        Mat4<Scalar> m = affine<Scalar>(rnd.rotationMatrix(), t);
        m[slot / 4][slot % 4] = bad;
        const AffineDecomposition<Scalar> d = affineDecompose(m);
        CHECK((d.status == DecomposeStatus::not_finite));
        CHECK(d.R == Mat3<Scalar>(Scalar(1)));
        CHECK(d.U == Mat3<Scalar>(Scalar(1)));
        CHECK(d.k == Vec3<Scalar>(Scalar(1)));
        CHECK(d.t == Vec3<Scalar>(Scalar(0)));
        CHECK(allFinite(Mat3<Scalar>(recompose(d))));
      }
    }
  }
  SUBCASE("repeated eigenvalues: uniform scale and a double eigenvalue, stable") {
    const Mat3<double> rot = rnd.rotationMatrix();
    const Mat4<Scalar> uniform = affine<Scalar>(rot * 3.0, t);
    const AffineDecomposition<Scalar> a = affineDecompose(uniform);
    const AffineDecomposition<Scalar> b = affineDecompose(uniform);
    CHECK((a.status == DecomposeStatus::ok));
    checkInvariants(a, uniform);
    CHECK(a.snuggleIndex == 0);
    CHECK(frobenius<double>(Mat3<double>(a.U) - Mat3<double>(1.0)) <= 16 * eps);
    CHECK(a.U == b.U);
    CHECK(a.k == b.k);
    const Mat4<Scalar> twoEqual = affine<Scalar>(rot * diag3(2, 2, 5), t);
    const AffineDecomposition<Scalar> c = affineDecompose(twoEqual);
    checkInvariants(c, twoEqual);
    CHECK(double(c.k.z) == doctest::Approx(5).epsilon(16 * eps));  // the distinct stretch stays on z
    CHECK(frobenius<double>(Mat4<double>(recomposeShearFree(c)) - Mat4<double>(twoEqual)) <= 64 * eps * 6);
  }
  SUBCASE("exact 180 degree rotations") {
    // Rx(180) = diag(1,-1,-1) exactly; and a half-turn about (1,1,0)/sqrt2: 2 n n^T - I.
    const Vec3<double> n = glm::normalize(Vec3<double>(1, 1, 0));
    const Mat3<double> halfTurn = glm::outerProduct(n, n) * 2.0 - Mat3<double>(1.0);
    for (const Mat3<double>& rot : {diag3(1, -1, -1), halfTurn}) {
      const Mat4<Scalar> m = affine<Scalar>(rot * diag3(2, 3, 4), t);
      const AffineDecomposition<Scalar> d = affineDecompose(m);
      CHECK((d.status == DecomposeStatus::ok));
      checkInvariants(d, m);
      CHECK(d.f == Scalar(1));
      CHECK(frobenius<double>(Mat3<double>(d.R) - rot) <= 16 * eps);
      CHECK(d.snuggleIndex == 0);
      CHECK(frobenius<double>(Mat3<double>(diag3(d.k.x, d.k.y, d.k.z)) - diag3(2, 3, 4)) <= 16 * eps * 5);
    }
    // Point reflection -I: f = -1, R = I.
    const Mat4<Scalar> m = affine<Scalar>(diag3(-2, -3, -4), t);
    const AffineDecomposition<Scalar> d = affineDecompose(m);
    CHECK(d.f == Scalar(-1));
    CHECK(frobenius<double>(Mat3<double>(d.R) - Mat3<double>(1.0)) <= 16 * eps);
  }
}

TEST_CASE_TEMPLATE("temporal snuggle is continuous along sweeps; identity snuggle may jump", Scalar, float, double) {
  // X(t) = R1(t) V(t) diag(k) V(t)^T with V(t) turning about a fixed random axis by w per step and k
  // distinct: the true stretch frame moves by exactly w per step, so with the previous U as
  // reference consecutive U's must be w apart (to eigenvector accuracy eps ||S|| / gap, gap >= 1 here,
  // ||S|| ~ 5: 64 eps margin), while the identity-referenced choice must jump somewhere in a full turn.
  const double eps = double(test::eps<Scalar>());
  Random rnd(31);
  for (int sweep = 0; sweep < 20; ++sweep) {
    const Vec3<double> axis = glm::normalize(Vec3<double>(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1)));
    const Mat3<double> r1 = rnd.rotationMatrix();
    const double w = 2 * kPi / 180;  // 2 degrees per step, 180 steps = a full turn
    std::optional<Mat3<double>> previous;
    Mat3<double> previousIdentityU(1.0);
    int identityJumps = 0;
    for (int i = 0; i <= 180; ++i) {
      const Mat3<double> v = glm::mat3_cast(glm::angleAxis(w * i, axis));
      const Mat4<Scalar> m = affine<Scalar>(r1 * v * diag3(1, 2, 4) * glm::transpose(v), {0, 0, 0});
      AffineOptions options;
      options.snuggleReference = previous;
      const AffineDecomposition<Scalar> d = affineDecompose(m, options);
      const AffineDecomposition<Scalar> id = affineDecompose(m);
      const Mat3<double> u(d.U), uid(id.U);
      if (previous) CHECK(angleByTrace(glm::transpose(*previous) * u) <= w + 64 * eps * 4 + 1e-6);
      if (i > 0 && angleByTrace(glm::transpose(previousIdentityU) * uid) > 4 * w) ++identityJumps;
      previous = u;
      previousIdentityU = uid;
    }
    CHECK(identityJumps >= 1);
  }
}

TEST_CASE_TEMPLATE("affineDecompose options: the default leaves out residuals and candidate angles, and changes nothing else",
                   Scalar, float, double) {
  Random rnd(5150);
  for (int i = 0; i < 500; ++i) {
    Mat4<double> m(rnd.rotationMatrix() * diag3(rnd.logScale(), rnd.logScale(), -rnd.logScale()) * rnd.shear());
    m[3] = Vec4<double>(rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-5, 5), 1);
    const AffineDecomposition<Scalar> full = affineDecompose(Mat4<Scalar>(m), withDiagnostics());
    const AffineDecomposition<Scalar> d = affineDecompose(Mat4<Scalar>(m));
    CHECK((d.status == full.status));
    CHECK(d.t == full.t);
    CHECK(d.Q == full.Q);
    CHECK(d.S == full.S);
    CHECK(d.R == full.R);
    CHECK(d.U == full.U);
    CHECK(d.k == full.k);
    CHECK(d.f == full.f);
    CHECK(d.snuggleIndex == full.snuggleIndex);
    // The winner's angle is always filled, and it is the same entry of the full table.
    CHECK(d.snuggleAngleRad == full.snuggleAngleRad);
    CHECK(full.snuggleAngleRad == full.snuggleCandidateAnglesRad[static_cast<std::size_t>(full.snuggleIndex)]);
    CHECK(std::isnan(d.residuals.reconstruction));
    CHECK(std::isnan(d.residuals.orthogonality));
    CHECK(std::isnan(d.residuals.symmetry));
    CHECK(std::all_of(d.snuggleCandidateAnglesRad.begin(), d.snuggleCandidateAnglesRad.end(),
                      [](Scalar a) { return std::isnan(a); }));
    CHECK(std::isfinite(full.residuals.reconstruction));
    // The chosen candidate is the one of smallest angle (ties within a few eps to the lowest index).
    const Scalar smallest = *std::min_element(full.snuggleCandidateAnglesRad.begin(), full.snuggleCandidateAnglesRad.end());
    CHECK(double(full.snuggleAngleRad) <= double(smallest) + 64 * double(test::eps<Scalar>()));
  }
}
