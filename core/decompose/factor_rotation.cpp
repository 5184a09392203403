// factorRotation: Q = (f I) R with f = sign(det Q).
#include "factor_rotation.hpp"

namespace skewlab {

template <class Scalar> RotationFactors<Scalar> factorRotation(const Mat3<Scalar>& q) {
  const Scalar f = glm::determinant(q) < Scalar(0) ? Scalar(-1) : Scalar(1);
  return {f, q * f};
}

template RotationFactors<float> factorRotation(const Mat3<float>&);
template RotationFactors<double> factorRotation(const Mat3<double>&);

}  // namespace skewlab
