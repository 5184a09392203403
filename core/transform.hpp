#pragma once
// Transform: a local position / rotation / scale triple and the matrices built from it.
#include "conventions.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace skewlab {

/// A local transform: position, unit-quaternion rotation and per-axis scale.
/// Its matrix is M = T(position) * R(rotation) * S(scale) (see conventions.hpp).
template <class Scalar> struct TransformT {
  Vec3<Scalar> position{Scalar(0)};
  Quat<Scalar> rotation{Scalar(1), Scalar(0), Scalar(0), Scalar(0)};  // w, x, y, z
  Vec3<Scalar> scale{Scalar(1)};

  template <class Other> TransformT<Other> cast() const {
    return {Vec3<Other>(position), Quat<Other>(rotation), Vec3<Other>(scale)};
  }
};
using Transform = TransformT<float>;

/// A quaternion's components as an array, {w, x, y, z}: the way to loop over them.
/// Never index a glm::qua itself: its operator[] is (&x)[i], pointer arithmetic beyond one member,
/// which the optimiser may assume never reaches the other members (docs/notes.md, 2026-12-18).
template <class Scalar> std::array<Scalar, 4> quatComponents(const Quat<Scalar>& q) { return {q.w, q.x, q.y, q.z}; }

/// Translation matrix T(p).
template <class Scalar> Mat4<Scalar> translationMatrix(const Vec3<Scalar>& p) {
  Mat4<Scalar> m(Scalar(1));
  m[3] = Vec4<Scalar>(p, Scalar(1));
  return m;
}

/// Builds M = T * R * S from the three parts directly (no matrix products): the columns of the
/// linear part are the rotated unit axes scaled by scale.x, .y, .z.
/// Precondition: rotation is a unit quaternion (a non-unit one also scales, as glm does).
template <class Scalar>
Mat4<Scalar> trsMatrix(const Vec3<Scalar>& position, const Quat<Scalar>& rotation, const Vec3<Scalar>& scale) {
  const Mat3<Scalar> r = glm::mat3_cast(rotation);
  Mat4<Scalar> m(Scalar(1));
  m[0] = Vec4<Scalar>(r[0] * scale.x, Scalar(0));
  m[1] = Vec4<Scalar>(r[1] * scale.y, Scalar(0));
  m[2] = Vec4<Scalar>(r[2] * scale.z, Scalar(0));
  m[3] = Vec4<Scalar>(position, Scalar(1));
  return m;
}

/// M = T * R * S of a transform. See also trsMatrix.
template <class Scalar> Mat4<Scalar> toMatrix(const TransformT<Scalar>& t) {
  return trsMatrix(t.position, t.rotation, t.scale);
}

/// The upper-left 3x3 (linear) part of an affine matrix.
template <class Scalar> Mat3<Scalar> linearPart(const Mat4<Scalar>& m) { return Mat3<Scalar>(m); }

/// The translation (last column) of an affine matrix.
template <class Scalar> Vec3<Scalar> translationPart(const Mat4<Scalar>& m) { return Vec3<Scalar>(m[3]); }

/// Affine matrix from a linear part and a translation.
template <class Scalar> Mat4<Scalar> affineMatrix(const Mat3<Scalar>& linear, const Vec3<Scalar>& t) {
  Mat4<Scalar> m(linear);
  m[3] = Vec4<Scalar>(t, Scalar(1));
  return m;
}

/// Unit quaternion for Euler angles "XYZ" in radians: R = Rz(e.z) * Ry(e.y) * Rx(e.x).
template <class Scalar> Quat<Scalar> quatFromEulerXYZ(const Vec3<Scalar>& e) {
  const Vec3<Scalar> x(Scalar(1), Scalar(0), Scalar(0)), y(Scalar(0), Scalar(1), Scalar(0)),
      z(Scalar(0), Scalar(0), Scalar(1));
  return glm::angleAxis(e.z, z) * glm::angleAxis(e.y, y) * glm::angleAxis(e.x, x);
}

/// Euler angles "XYZ" in radians of a unit quaternion, the inverse of quatFromEulerXYZ.
/// Returns x, z in (-pi, pi] and y in [-pi/2, pi/2]. At gimbal lock (|y| = pi/2) x is set to 0
/// and the whole remaining rotation goes to z.
template <class Scalar> Vec3<Scalar> eulerXYZFromQuat(const Quat<Scalar>& q) {
  const Mat3<Scalar> r = glm::mat3_cast(glm::normalize(q));
  // R = Rz Ry Rx has r[0][2] = -sin(y) (column 0, row 2).
  const Scalar sy = glm::clamp(-r[0][2], Scalar(-1), Scalar(1));
  // atan2 of sin y against cos y = |column 0's first two rows|, not asin(sin y): asin amplifies the
  // rounding of sin y by 1 / cos y near gimbal lock.
  const Scalar y = std::atan2(sy, std::hypot(r[0][0], r[0][1]));
  if (std::abs(sy) < Scalar(1) - Scalar(16) * std::numeric_limits<Scalar>::epsilon()) {
    const Scalar x = std::atan2(r[1][2], r[2][2]);
    const Scalar z = std::atan2(r[0][1], r[0][0]);
    return {x, y, z};
  }
  // Gimbal lock: only x - z (or x + z) is determined; put it all in z.
  const Scalar z = std::atan2(-r[1][0], r[1][1]);
  return {Scalar(0), y, z};
}

}  // namespace skewlab
