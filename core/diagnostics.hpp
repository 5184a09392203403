#pragma once
// Per-node diagnostics of a world matrix: how far its basis is from a rotation times a scale.
#include "conventions.hpp"

#include <cmath>
#include <limits>

namespace skewlab {

/// What a teacher reads off a world matrix's linear part L = [x y z] (its basis columns).
template <class Scalar> struct BasisDiagnostics {
  Scalar det;                // det(L): volume scale, negative when mirrored
  Vec3<Scalar> axisLengths;  // |x|, |y|, |z|
  Scalar angleXYDeg;         // angle between x and y, degrees; 90 without shear
  Scalar angleYZDeg;
  Scalar angleZXDeg;
  Scalar skewXYDeg;  // 90 - angleXYDeg: 0 for an orthogonal basis
  Scalar skewYZDeg;
  Scalar skewZXDeg;
};

namespace detail {
template <class Scalar> Scalar angleBetweenDeg(const Vec3<Scalar>& a, const Vec3<Scalar>& b) {
  const Scalar la = glm::length(a), lb = glm::length(b);
  if (!(la > Scalar(0)) || !(lb > Scalar(0))) return std::numeric_limits<Scalar>::quiet_NaN();
  // atan2(|a x b|, a . b) keeps full precision near 0 and 180 degrees, unlike acos.
  return degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}
}  // namespace detail

/// Diagnostics of the linear part of an affine matrix M (column vectors, see conventions.hpp).
///   det = det(L), lengths = |L e_i|, angle_ij = angle(L e_i, L e_j), skew_ij = 90 - angle_ij.
/// Degenerate input: an angle involving a zero-length (or non-finite) axis is a quiet NaN, and so is
/// its skew; callers print it as undefined. det and lengths are always computed.
template <class Scalar> BasisDiagnostics<Scalar> diagnoseBasis(const Mat4<Scalar>& m) {
  const Vec3<Scalar> x(m[0]), y(m[1]), z(m[2]);
  BasisDiagnostics<Scalar> d{};
  d.det = glm::determinant(Mat3<Scalar>(m));
  d.axisLengths = {glm::length(x), glm::length(y), glm::length(z)};
  d.angleXYDeg = detail::angleBetweenDeg(x, y);
  d.angleYZDeg = detail::angleBetweenDeg(y, z);
  d.angleZXDeg = detail::angleBetweenDeg(z, x);
  d.skewXYDeg = Scalar(90) - d.angleXYDeg;
  d.skewYZDeg = Scalar(90) - d.angleYZDeg;
  d.skewZXDeg = Scalar(90) - d.angleZXDeg;
  return d;
}

}  // namespace skewlab
