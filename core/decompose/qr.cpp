// Modified Gram-Schmidt QR with a cross-product fallback for nearly dependent columns.
#include "qr.hpp"

#include "matrix_util.hpp"

namespace skewlab {

template <class Scalar> QrResult<Scalar> qrDecompose(const Mat3<Scalar>& a) {
  using namespace decompose_detail;
  // 16 eps: below this the Gram-Schmidt remainder is dominated by the rounding of the projections
  // (a dot product of 3 terms plus a subtraction is a few eps of |a_j|), so its direction is noise.
  const Scalar dependentTol = Scalar(16) * std::numeric_limits<Scalar>::epsilon();

  QrResult<Scalar> out{identity3<Scalar>(), Mat3<Scalar>(Scalar(0))};
  const Scalar big = maxAbs(a);
  if (!(big > Scalar(0)) || !std::isfinite(big)) {
    out.R = glm::transpose(out.Q) * a;
    return out;
  }
  // Work on the power-of-two-normalised copy: lengths of 1e30-sized float columns would overflow.
  const Mat3<Scalar> an = scaledByPow2(a, -binaryExponent(big));
  const Scalar scale = frobeniusNorm(an);

  // Phase 1: first column.
  Vec3<Scalar> q0;
  const Scalar len0 = glm::length(an[0]);
  if (len0 > dependentTol * scale)
    q0 = an[0] / len0;
  else
    q0 = Vec3<Scalar>(Scalar(1), Scalar(0), Scalar(0));  // a0 ~ 0: any unit vector keeps R triangular

  // Phase 2: second column, modified Gram-Schmidt with one re-orthogonalisation.
  Vec3<Scalar> w = an[1] - glm::dot(q0, an[1]) * q0;
  w -= glm::dot(q0, w) * q0;
  const Scalar len1 = glm::length(w);
  const Scalar ref1 = std::max(glm::length(an[1]), scale);
  Vec3<Scalar> q1 = len1 > dependentTol * ref1 ? w / len1 : anyPerpendicular(q0);

  // Phase 3: the third column by cross product: orthonormal to working precision and det Q = +1.
  const Vec3<Scalar> q2 = glm::cross(q0, q1);

  out.Q = Mat3<Scalar>(q0, q1, q2);
  out.R = glm::transpose(out.Q) * a;
  // Below the diagonal Q^T A holds only rounding (q1.a0, q2.a0, q2.a1 vanish by construction).
  out.R[0][1] = out.R[0][2] = out.R[1][2] = Scalar(0);
  return out;
}

template QrResult<float> qrDecompose(const Mat3<float>&);
template QrResult<double> qrDecompose(const Mat3<double>&);

}  // namespace skewlab
