#pragma once
// rankDeficientPolar: Phase 3 of polarDecompose, the construction used when X is numerically
// rank-deficient (or its hand is not determined). Internal to core/decompose; callers use
// polarDecompose. It does NOT test whether X is rank-deficient: polarDecompose decides that.
#include "polar.hpp"

namespace skewlab::decompose_detail {

/// Q S = X with Q a rotation (det +1) and S symmetric PSD, for any finite X (see polar.hpp, Phase 3).
///   status singular, converged true, iterations 0. X == 0 gives Q = I, S = 0.
/// Preconditions: X finite (polarDecompose checks it first).
/// See also polarDecompose.
template <class Scalar> PolarResult<Scalar> rankDeficientPolar(const Mat3<Scalar>& x);

}  // namespace skewlab::decompose_detail
