#pragma once
// skewlab's conventions, stated once. Every other file follows these.
//
// * Column vectors: a point transforms as p' = M * p (GLM, OpenGL, GLSL).
// * Column-major storage: m[c][r] is column c, row r; the translation of a 4x4 affine matrix is
//   its last column, m[3][0..2], i.e. flat indices 12, 13, 14.
// * Right-handed coordinates; the planar lessons look down -Z at the XY plane.
// * Angles are radians everywhere inside the library; degrees appear only at the UI/CLI edge
//   (and in diagnostics whose names end in `Deg`).
// * A local transform is M = T * R * S: scale first, then rotate, then translate.
// * Euler angles "XYZ" mean rotate about X, then Y, then Z (fixed axes): R = Rz * Ry * Rx.
// * A hierarchy accumulates as M_world(child) = M_world(parent) * M_local(child).
//
// Mapping from the source text (accumulating-matrices.txt), which writes row vectors:
// * text: v' = v * M            -> here: v' = M * v        (every matrix is transposed)
// * text: World = Local * Parent -> here: World = Parent * Local
// * text: S * R * T              -> here: T * R * S
// * text: translation in the last row (A[3][0..2]) -> here: last column; both sit at flat
//   indices 12..14, because row-major-of-the-transpose equals column-major.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skewlab {

template <class Scalar> using Vec3 = glm::vec<3, Scalar, glm::defaultp>;
template <class Scalar> using Vec4 = glm::vec<4, Scalar, glm::defaultp>;
template <class Scalar> using Mat3 = glm::mat<3, 3, Scalar, glm::defaultp>;
template <class Scalar> using Mat4 = glm::mat<4, 4, Scalar, glm::defaultp>;
template <class Scalar> using Quat = glm::qua<Scalar, glm::defaultp>;

/// Degrees to radians at the UI edge.
template <class Scalar> constexpr Scalar radians(Scalar degrees) { return degrees * Scalar(0.017453292519943295769); }
/// Radians to degrees at the UI edge.
template <class Scalar> constexpr Scalar degrees(Scalar radians) { return radians * Scalar(57.295779513082320877); }

}  // namespace skewlab
