// Non-iterative symmetric 3x3 eigen-decomposition (Smith 1961 for the eigenvalues; Eberly 2014,
// "A Robust Eigensolver for 3 x 3 Symmetric Matrices", Geometric Tools, for the eigenvectors).
#include "spectral_direct.hpp"

#include "detail/decompose_rules.hpp"
#include "detail/matrix_util.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace skewlab {

namespace {

using namespace detail;
using Work = double;

// Phase 5's acceptance bound on ||offdiag(U^T S U)||_F / ||S||_F: 32 eps of double for double
// input; one eps of float for float input (U and k are rounded to float anyway).
template <class Scalar> constexpr double acceptOffDiagonal() {
  return std::is_same_v<Scalar, float> ? double(std::numeric_limits<float>::epsilon())
                                       : kDirectEigenAcceptEps * std::numeric_limits<double>::epsilon();
}

// The isolated eigenvector and a unit vector perpendicular to it, from the rows r_i of the symmetric
// m = S' - lambda I (each r_i is perpendicular to the eigenvector): v is the longest cross product
// of two rows, normalised; a is the longer of those two rows, normalised. Both zero when m is zero
// to working precision.
struct NullBasis {
  Vec3<Work> v, a;
};
NullBasis nullBasis(const Mat3<Work>& m) {
  const Vec3<Work> c01 = glm::cross(m[0], m[1]), c02 = glm::cross(m[0], m[2]), c12 = glm::cross(m[1], m[2]);
  const Work d01 = glm::dot(c01, c01), d02 = glm::dot(c02, c02), d12 = glm::dot(c12, c12);
  const Work n0 = glm::dot(m[0], m[0]), n1 = glm::dot(m[1], m[1]), n2 = glm::dot(m[2], m[2]);
  // Selections by value, not by branches: which pair wins is data-dependent and unpredictable.
  const bool pick01 = d01 >= d02 && d01 >= d12, pick02 = !pick01 && d02 >= d12;
  const Vec3<Work> c = pick01 ? c01 : (pick02 ? c02 : c12);
  const Work dc = pick01 ? d01 : (pick02 ? d02 : d12);
  // The pair's longer row: (0, 1), (0, 2) or (1, 2).
  const bool firstLonger = pick01 ? n0 >= n1 : (pick02 ? n0 >= n2 : n1 >= n2);
  const int row = firstLonger ? (pick01 || pick02 ? 0 : 1) : (pick01 ? 1 : 2);
  const Work dr = row == 0 ? n0 : (row == 1 ? n1 : n2);
  if (!(dc > 0) || !(dr > 0)) return {Vec3<Work>(0), Vec3<Work>(0)};
  return {c * (1 / std::sqrt(dc)), m[row] * (1 / std::sqrt(dr))};
}

}  // namespace

template <class Scalar> DirectEigenResult<Scalar> directEigen(const Mat3<Scalar>& s) {
  DirectEigenResult<Scalar> out{identity3<Scalar>(), Vec3<Scalar>(Scalar(0)), 0.0, false};
  const Mat3<Scalar> sym = symmetricPart(s);
  if (!allFinite(sym)) return out;

  // Phase 1: float as is (no square of a float under- or overflows in double); double by a power
  // of two. Then the shift by the mean eigenvalue.
  const int e = doubleWorkExponent(sym);
  const Mat3<Work> sn = e == 0 ? Mat3<Work>(sym) : Mat3<Work>(scaledByPow2(sym, -e));
  const Work normSq = sumOfSquares(sn);
  if (!(normSq > 0)) {
    out.accepted = true;  // S = 0: U = I, k = 0
    return out;
  }
  // Already diagonal to the input's rounding (Jacobi's negligibility test, in the input's eps):
  // U = I and k = the diagonal, as Jacobi returns without a sweep, so a repeated eigenvalue's
  // noise never picks an arbitrary frame.
  // (Tested on the double copy: float entries near 1e+-30 would under/overflow their products.)
  const Work epsS = std::numeric_limits<Scalar>::epsilon();
  const Work floorS = epsS * epsS * std::sqrt(normSq);
  if (offDiagonalNegligible(sn[1][0], sn[0][0], sn[1][1], floorS, epsS) &&
      offDiagonalNegligible(sn[2][0], sn[0][0], sn[2][2], floorS, epsS) &&
      offDiagonalNegligible(sn[2][1], sn[1][1], sn[2][2], floorS, epsS)) {
    for (int i = 0; i < 3; ++i) out.k[i] = sym[i][i];
    out.accepted = true;
    return out;
  }
  const Work m = (sn[0][0] + sn[1][1] + sn[2][2]) / 3;
  Mat3<Work> shifted = sn;
  for (int i = 0; i < 3; ++i) shifted[i][i] -= m;
  const Work h = sumOfSquares(shifted) / 2;  // the cubic's -mu coefficient: ||K||^2 / 2
  Mat3<Work> u(1.0);
  Vec3<Work> k(m);
  double offSq = 0;
  if (h > 0) {
    // Phase 2: the isolated eigenvalue of K = shifted, a simple root of mu^3 - h mu - det K: for
    // det K >= 0 the largest, in [sqrt h, sqrt(4 h / 3)], else the smallest (the same for -K).
    // Halley from the upper bound; f' >= 2 h there, so the root is well separated.
    const Work detK = glm::determinant(shifted);
    const Work side = detK >= 0 ? 1 : -1;
    const Work r = side * detK;
    Work mu = std::sqrt(4 * h / 3);
    for (int step = 0; step < kMaxHalleySteps; ++step) {
      const Work f = (mu * mu - h) * mu - r;
      const Work df = 3 * mu * mu - h;
      const Work delta = 2 * f * df / (2 * df * df - f * 6 * mu);
      mu -= delta;
      if (std::abs(delta) <= kDirectRootStepEps * std::numeric_limits<Work>::epsilon() * mu) break;
    }
    // Phase 3: its eigenvector, the longest cross product of two rows of S' - lambda I.
    Mat3<Work> minusLambda = shifted;
    for (int i = 0; i < 3; ++i) minusLambda[i][i] -= side * mu;
    const NullBasis basis = nullBasis(minusLambda);
    const Vec3<Work> v = basis.v, a = basis.a;
    if (glm::dot(v, v) > 0) {
      // Phase 4: one exact Jacobi rotation of the 2x2 block in v's complement (a, b).
      const Vec3<Work> b = glm::cross(v, a);  // (v, a, b) is right-handed
      const Vec3<Work> sv = sn * v, sa = sn * a, sb = sn * b;
      const Work aa = glm::dot(a, sa), ab = glm::dot(a, sb), bb = glm::dot(b, sb);
      Work c = 1, t = 0;
      // The plane's 2x2 block is left as it is when its off-diagonal is rounding noise (a repeated
      // eigenvalue: any basis of the plane is an eigenbasis; rotating on noise would spin it).
      if (!offDiagonalNegligible(ab, aa, bb, floorS, epsS)) {
        const Work theta = (bb - aa) / (2 * ab);
        t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(1 + theta * theta));
        c = 1 / std::sqrt(1 + t * t);
      }
      const Work sine = t * c;
      u = Mat3<Work>(v, a * c - b * sine, a * sine + b * c);  // still right-handed: a rotation of (a, b)
      // Phase 5: Rayleigh quotients (the 2x2 block's by Golub & Van Loan's update) and the
      // off-diagonal of U^T S' U: v's coupling to the plane, and the rotated block's rounding.
      k = Vec3<Work>(glm::dot(v, sv), aa - t * ab, bb + t * ab);
      const Work va = glm::dot(v, sa), vb = glm::dot(v, sb);
      const Work blockOff = (c * c - sine * sine) * ab + c * sine * (aa - bb);
      offSq = 2 * ((va * va + vb * vb) + blockOff * blockOff);
    } else {
      offSq = std::numeric_limits<double>::infinity();
    }
  }
  out.offDiagonal = std::sqrt(offSq / normSq);
  out.U = Mat3<Scalar>(u);
  out.k = Vec3<Scalar>(k);
  if (e != 0)
    for (int i = 0; i < 3; ++i) out.k[i] = std::ldexp(out.k[i], e);
  out.accepted = out.offDiagonal <= acceptOffDiagonal<Scalar>() && allFinite(out.k);
  return out;
}

template DirectEigenResult<float> directEigen(const Mat3<float>&);
template DirectEigenResult<double> directEigen(const Mat3<double>&);

}  // namespace skewlab
