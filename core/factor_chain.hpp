#pragma once
// The factor-chain lesson: a node's world matrix built up one factor at a time,
//   I -> Uᵀ -> K Uᵀ -> U K Uᵀ = S -> Q S = X -> T X = M,
// each factor grown from the identity (rotations by slerp, scales linearly, the flip f through zero,
// the translation linearly). The renderer and the app both draw exactly these matrices.
// What it does NOT do: decompose (pass core's AffineDecomposition) or know about time or frames.
#include "decompose/affine.hpp"
#include "transform.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace skewlab {

/// Number of transitions in the chain; lesson time runs over [0, kFactorChainSteps].
inline constexpr int kFactorChainSteps = 5;

/// The formula reached at the end of each transition (index 0 is the start, I).
inline constexpr std::array<std::string_view, kFactorChainSteps + 1> kFactorChainFormulas{
    "I", "Uᵀ", "K·Uᵀ", "U·K·Uᵀ = S", "Q·S = X", "T·X = M"};

/// One moment of the lesson.
template <class Scalar> struct FactorChainFrame {
  Mat4<Scalar> matrix;         // what the rectangle is drawn with now
  Mat4<Scalar> previousStage;  // the completed stage before the current transition (for a ghost)
  int step;                    // 1..5: the transition under way (formula kFactorChainFormulas[step])
  Scalar fraction;             // 0..1 within that transition
};

namespace detail {
template <class Scalar> Mat3<Scalar> slerpFromIdentity(const Mat3<Scalar>& rotation, Scalar s) {
  const Quat<Scalar> q = glm::quat_cast(rotation);
  return glm::mat3_cast(glm::slerp(Quat<Scalar>(Scalar(1), Scalar(0), Scalar(0), Scalar(0)), q, s));
}
template <class Scalar> Mat3<Scalar> scaleFromIdentity(const Vec3<Scalar>& k, Scalar s) {
  Mat3<Scalar> m(Scalar(1));
  for (int i = 0; i < 3; ++i) m[i][i] = Scalar(1) + (k[i] - Scalar(1)) * s;
  return m;
}
}  // namespace detail

/// The transition under way at lesson time `time` (clamped to [0, 5]): ceil(time), at least 1.
/// factorChainAt's `step`; the caption and the keyframe list name it.
template <class Scalar> int factorChainStepAt(Scalar time) {
  return std::max(1, static_cast<int>(std::ceil(std::clamp(time, Scalar(0), Scalar(kFactorChainSteps)))));
}

/// The lesson at time `time` in [0, 5] (clamped): transition ceil(time) is `fraction` done.
///   1: slerp(I, Uᵀ, s)            2: lerp(I, K, s) · Uᵀ          3: slerp(I, U, s) · K Uᵀ
///   4: lerp(1, f, s) · slerp(I, R, s) · S   (a mirror passes through zero: the flip)
///   5: T(s · t) · X
/// Precondition: d has finite factors (any status but not_finite draws sensibly).
template <class Scalar> FactorChainFrame<Scalar> factorChainAt(const AffineDecomposition<Scalar>& d, Scalar time) {
  time = std::clamp(time, Scalar(0), Scalar(kFactorChainSteps));
  const int step = factorChainStepAt(time);
  const Scalar s = time - Scalar(step - 1);
  const Mat3<Scalar> ut = d.Ut, kut = d.K * d.Ut, stretch = d.U * kut, x = d.F * d.R * stretch;
  Mat3<Scalar> now(Scalar(1)), before(Scalar(1));
  Vec3<Scalar> translation(Scalar(0));
  switch (step) {
    case 1:
      now = detail::slerpFromIdentity(ut, s);
      break;
    case 2:
      before = ut;
      now = detail::scaleFromIdentity(d.k, s) * ut;
      break;
    case 3:
      before = kut;
      now = detail::slerpFromIdentity(d.U, s) * kut;
      break;
    case 4:
      before = stretch;
      now = (Scalar(1) + (d.f - Scalar(1)) * s) * detail::slerpFromIdentity(d.R, s) * stretch;
      break;
    default:
      before = x;
      now = x;
      translation = d.t * s;
      break;
  }
  return {affineMatrix(now, translation), affineMatrix(before, Vec3<Scalar>(Scalar(0))), step, s};
}

/// The completed stage `stage` (0..5) of the chain: I, Uᵀ, K Uᵀ, U K Uᵀ, F R U K Uᵀ, T F R U K Uᵀ.
/// Stage 5 equals M to the decomposition's reconstruction residual.
template <class Scalar> Mat4<Scalar> factorChainStage(const AffineDecomposition<Scalar>& d, int stage) {
  return factorChainAt(d, Scalar(std::clamp(stage, 0, kFactorChainSteps))).matrix;
}

}  // namespace skewlab
