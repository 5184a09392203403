// Phase 3 of polarDecompose: X = Q S for a numerically rank-deficient X (see polar.hpp), built on a
// one-sided Jacobi SVD of X itself (see rank_deficient_polar.hpp).
#include "detail/rank_deficient_polar.hpp"

#include "detail/matrix_util.hpp"
#include "detail/tolerances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace skewlab::detail {

// Singular values at or below kSingularRcondEps eps s_1 are dropped: the rank threshold of
// polar.hpp Phase 1 (tolerances.hpp), so the path keeps exactly what Phase 1 could not tell from 0.

template <class Scalar> OneSidedJacobiSvd<Scalar> oneSidedJacobiSvd(const Mat3<Scalar>& x) {
  // Float input is rotated in double: the squared norms and dot products of its tiny columns (down
  // to float's subnormals) are then exact enough to test and to rotate on, instead of underflowing
  // to noise. The stopping test keeps float's eps, so it stops where float precision ends.
  using Work = std::conditional_t<std::is_same_v<Scalar, float>, double, Scalar>;
  const Work tol = Work(kOneSidedJacobiTolEps) * Work(std::numeric_limits<Scalar>::epsilon());
  const Work eps = std::numeric_limits<Work>::epsilon();
  Mat3<Work> a(x), v = identity3<Work>();
  OneSidedJacobiSvd<Scalar> out{};
  out.converged = false;

  // Phase 1: cyclic sweeps over the column pairs (Hestenes 1958; Rutishauser's choice of t).
  constexpr std::array<std::pair<int, int>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};
  while (out.sweeps < kOneSidedJacobiMaxSweeps) {
    ++out.sweeps;
    bool rotated = false;
    for (const auto& [p, q] : kPairs) {
      const Work alpha = glm::dot(a[p], a[p]), beta = glm::dot(a[q], a[q]), gamma = glm::dot(a[p], a[q]);
      // sqrt of each separately: alpha * beta may underflow for a tiny column.
      if (!(std::abs(gamma) > tol * std::sqrt(alpha) * std::sqrt(beta))) continue;
      rotated = true;
      const Work zeta = (beta - alpha) / (Work(2) * gamma);
      const Work az = std::abs(zeta);
      // For az >= 1/eps, 1 + az^2 rounds to az^2, so both forms give 1 / (2 az); this one cannot overflow.
      const Work tAbs = az < Work(1) / eps ? Work(1) / (az + std::sqrt(Work(1) + az * az)) : Work(0.5) / az;
      const Work t = zeta < Work(0) ? -tAbs : tAbs;
      const Work c = Work(1) / std::sqrt(Work(1) + t * t);
      const Work s = c * t;
      const Vec3<Work> ap = a[p], aq = a[q], vp = v[p], vq = v[q];
      a[p] = c * ap - s * aq;
      a[q] = s * ap + c * aq;
      v[p] = c * vp - s * vq;
      v[q] = s * vp + c * vq;
    }
    if (!rotated) {
      out.converged = true;
      break;
    }
  }

  // Phase 2: singular values = column norms, sorted descending (columns of A and V together).
  std::array<Work, 3> norms{glm::length(a[0]), glm::length(a[1]), glm::length(a[2])};
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return norms[i] > norms[j]; });
  for (int i = 0; i < 3; ++i) {
    out.W[i] = Vec3<Scalar>(a[order[i]]);
    out.V[i] = Vec3<Scalar>(v[order[i]]);
    out.sigma[i] = Scalar(norms[order[i]]);
  }
  return out;
}

template <class Scalar> PolarResult<Scalar> rankDeficientPolar(const Mat3<Scalar>& x) {
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, true, {}, {}, DecomposeStatus::singular};
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar big = maxAbs(x);
  if (!(big > Scalar(0))) {
    out.S = Mat3<Scalar>(Scalar(0));
    return out;
  }
  // Phase 1: one-sided Jacobi on the normalised X (exact rescaling; Q does not depend on the scale).
  const Mat3<Scalar> xn = scaledByPow2(x, -binaryExponent(big));
  const OneSidedJacobiSvd<Scalar> svd = oneSidedJacobiSvd(xn);

  // Phase 2: U from W's columns above the drop threshold, completed by cross products.
  const Vec3<Scalar> u0 = svd.W[0] / svd.sigma[0];  // sigma_1 >= 0.5: the largest entry of xn is in [0.5, 1)
  Vec3<Scalar> u1;
  if (svd.sigma[1] > Scalar(kSingularRcondEps) * eps * svd.sigma[0]) {
    const Vec3<Scalar> w1 = svd.W[1] - glm::dot(u0, svd.W[1]) * u0;  // remove Jacobi's <= 8 eps non-orthogonality
    u1 = w1 / glm::length(w1);
  } else {
    u1 = anyPerpendicular(u0);
  }
  // u_3 = +-u_1 x u_2 (unit and orthogonal to u_1, u_2 to rounding, either sign). Kept (sigma_3 above the threshold,
  // so X has a hand): the side of w_3, det Q = sign det X and S stays PSD. Dropped: det Q = +1.
  Vec3<Scalar> u2 = glm::cross(u0, u1);
  const bool keepThird = svd.sigma[2] > Scalar(kSingularRcondEps) * eps * svd.sigma[0];
  if (keepThird ? glm::dot(u2, svd.W[2]) < Scalar(0) : glm::determinant(svd.V) < Scalar(0)) u2 = -u2;

  // Phase 3: Q = U V^T, S = sym(Q^T X) on X as given.
  out.Q = Mat3<Scalar>(u0, u1, u2) * glm::transpose(svd.V);
  out.S = symmetricPart(glm::transpose(out.Q) * x);
  return out;
}

template OneSidedJacobiSvd<float> oneSidedJacobiSvd(const Mat3<float>&);
template OneSidedJacobiSvd<double> oneSidedJacobiSvd(const Mat3<double>&);
template PolarResult<float> rankDeficientPolar(const Mat3<float>&);
template PolarResult<double> rankDeficientPolar(const Mat3<double>&);

}  // namespace skewlab::detail
