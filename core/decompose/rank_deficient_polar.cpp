// Phase 3 of polarDecompose: X = Q S for a numerically rank-deficient X (see polar.hpp).
#include "rank_deficient_polar.hpp"

#include "matrix_util.hpp"
#include "spectral.hpp"

#include <algorithm>
#include <array>

namespace skewlab::decompose_detail {

namespace {
constexpr int kSingularRcondEps = 8;  // singular values below 8 eps s_1 are dropped (see polar.hpp)
}  // namespace

template <class Scalar> PolarResult<Scalar> rankDeficientPolar(const Mat3<Scalar>& x) {
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, true, {}, {}, DecomposeStatus::singular};
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  out.status = DecomposeStatus::singular;
  out.converged = true;
  const Scalar big = maxAbs(x);
  if (!(big > Scalar(0))) {
    out.Q = identity3<Scalar>();
    out.S = Mat3<Scalar>(Scalar(0));
    return out;
  }
  const Mat3<Scalar> xn = scaledByPow2(x, -binaryExponent(big));
  const SpectralResult<Scalar> gram = spectralDecompose(glm::transpose(xn) * xn);
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return gram.k[a] > gram.k[b]; });
  const Vec3<Scalar> v0 = gram.U[order[0]], v1 = gram.U[order[1]], v2 = gram.U[order[2]];

  const Vec3<Scalar> w0 = xn * v0;
  const Scalar s0 = glm::length(w0);  // >= 0.5: the largest entry of xn is in [0.5, 1)
  const Vec3<Scalar> u0 = w0 / s0;
  Vec3<Scalar> w1 = xn * v1;
  w1 -= glm::dot(u0, w1) * u0;  // X v1 is orthogonal to u0 in exact arithmetic; remove the rounding
  const Scalar s1 = glm::length(w1);
  const Vec3<Scalar> u1 = s1 > Scalar(kSingularRcondEps) * eps * s0 ? w1 / s1 : anyPerpendicular(u0);
  Vec3<Scalar> u2 = glm::cross(u0, u1);
  const Mat3<Scalar> v(v0, v1, v2);
  if (glm::determinant(v) < Scalar(0)) u2 = -u2;  // det Q = det U det V = +1
  out.Q = Mat3<Scalar>(u0, u1, u2) * glm::transpose(v);
  out.S = symmetricPart(glm::transpose(out.Q) * x);
  return out;
}

template PolarResult<float> rankDeficientPolar(const Mat3<float>&);
template PolarResult<double> rankDeficientPolar(const Mat3<double>&);

}  // namespace skewlab::decompose_detail
