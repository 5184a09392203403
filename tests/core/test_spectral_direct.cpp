// directEigen: invariants on seeded stretch families (float and double), repeated and nearly
// repeated eigenvalues, then the same eigenvalues by a second route (Jacobi), then degenerate input.
#include "test_decompose_helpers.hpp"

#include <skewlab/decompose/spectral.hpp>
#include <skewlab/decompose/spectral_direct.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <array>

using namespace skewlab;
using namespace skewlab::test;

namespace {

template <class Scalar> std::array<double, 3> sorted(const Vec3<Scalar>& k) {
  std::array<double, 3> out{double(k.x), double(k.y), double(k.z)};
  std::sort(out.begin(), out.end());
  return out;
}

// S = U K U^T to k eps ||S||, U orthogonal with det +1 to k eps. The direct solver works in double
// and rounds U and k once: ||U^T U - I|| <= ~3 eps of Scalar, and the reconstruction adds the
// accepted off-diagonal (<= 32 eps of double) to ~3 + 3 eps of rounding; 8 eps (float) and
// 48 eps (double) bound them.
template <class Scalar> void checkInvariants(const Mat3<Scalar>& s, const DirectEigenResult<Scalar>& r) {
  const double eps = test::eps<Scalar>();
  const double k = std::is_same_v<Scalar, float> ? 8 : 48;
  REQUIRE(r.accepted);
  const Mat3<double> u(r.U);
  CHECK(frobenius<double>(glm::transpose(u) * u - Mat3<double>(1.0)) <= k * eps);
  CHECK(glm::determinant(u) > 0);
  const Mat3<double> rebuilt = u * diag3(r.k.x, r.k.y, r.k.z) * glm::transpose(u);
  CHECK(frobenius<double>(rebuilt - Mat3<double>(s)) <= k * eps * frobenius<double>(s));
}

template <class Scalar> void stretchSweep(std::uint64_t seed) {
  Random rng(seed);
  double worstOff = 0;
  for (int i = 0; i < 20000; ++i) {
    const Mat3<double> v = rng.rotationMatrix();
    Mat3<double> d = diag3(rng.logScale(), rng.logScale(), rng.logScale());
    if (i % 5 == 0) d[1][1] = d[0][0];                     // an exactly repeated pair
    if (i % 7 == 0) d[2][2] = d[0][0] * (1 + 1e-9);        // a nearly repeated pair
    const Mat3<Scalar> s(v * d * glm::transpose(v));
    const DirectEigenResult<Scalar> r = directEigen(s);
    checkInvariants(s, r);
    worstOff = std::max(worstOff, r.offDiagonal);
    // Second route: Jacobi's eigenvalues, sorted, agree to the rounding of S (Weyl: a perturbation
    // E moves each eigenvalue by <= ||E||_2; both methods are backward stable to ~8 eps ||S||).
    const SpectralResult<Scalar> jacobi = spectralDecompose(s, {SpectralMethod::jacobi});
    const std::array<double, 3> a = sorted(r.k), b = sorted(jacobi.k);
    for (int j = 0; j < 3; ++j) CHECK(std::abs(a[j] - b[j]) <= 16 * eps<Scalar>() * frobenius<double>(s));
  }
  MESSAGE("worst off-diagonal / ||S|| = " << worstOff / eps<double>() << " eps(double)");
}

}  // namespace

TEST_CASE("directEigen: invariants and Jacobi's eigenvalues on the stretch family, float and double") {
  stretchSweep<float>(1601);
  stretchSweep<double>(1602);
}

TEST_CASE("directEigen: known values") {
  SUBCASE("a diagonal matrix keeps its eigenvalues") {
    const DirectEigenResult<double> r = directEigen(diag3(3, 1, 2));
    REQUIRE(r.accepted);
    CHECK(sorted(r.k) == std::array<double, 3>{1, 2, 3});
  }
  SUBCASE("a multiple of the identity: U = I") {
    const DirectEigenResult<float> r = directEigen(Mat3<float>(2.5f));
    REQUIRE(r.accepted);
    CHECK(r.U == Mat3<float>(1.0f));
    CHECK(r.k == Vec3<float>(2.5f));
  }
  SUBCASE("rank 1: u u^T has eigenvalues 0, 0, |u|^2") {
    const Vec3<double> u(1, 2, 2);
    const Mat3<double> s = glm::outerProduct(u, u);
    const DirectEigenResult<double> r = directEigen(s);
    checkInvariants(s, r);
    const std::array<double, 3> k = sorted(r.k);
    CHECK(std::abs(k[0]) <= 16 * eps<double>() * 9);
    CHECK(std::abs(k[2] - 9) <= 16 * eps<double>() * 9);
  }
  SUBCASE("scale does not matter: 1e-30 S and 1e30 S in float") {
    const Mat3<double> v = rotZ(0.4) * rotX(1.2);
    const Mat3<float> s(v * diag3(1, 4, 9) * glm::transpose(v));
    for (float scale : {1e-30f, 1e30f}) checkInvariants(s * scale, directEigen(s * scale));
  }
}

TEST_CASE("directEigen: non-finite input is rejected, spectralDecompose then answers as Jacobi does") {
  Mat3<float> s(1.0f);
  s[1][1] = std::numeric_limits<float>::quiet_NaN();
  const DirectEigenResult<float> r = directEigen(s);
  CHECK_FALSE(r.accepted);
  CHECK(r.U == Mat3<float>(1.0f));
  const SpectralResult<float> viaOption = spectralDecompose(s, {SpectralMethod::direct});
  CHECK_FALSE(viaOption.converged);
  CHECK((viaOption.methodUsed == SpectralMethod::jacobi));
}
