#pragma once
// The decomposition's shared predicates (decompose_rules.inl) for the scalar units: compiled once
// here over a plain float or double in namespace skewlab::detail, with the scalar lane operations
// of tolerances.hpp. The SIMD kernel compiles its own copy over its lane type (batch_kernel.inl).
#include "tolerances.hpp"

namespace skewlab::detail {
#define SKEWLAB_RULE inline
#include "decompose_rules.inl"
#undef SKEWLAB_RULE
}  // namespace skewlab::detail
