#pragma once
// DecomposeStatus: how a decomposition ended. Only the enum and its printable name; it does NOT
// carry error details (the result structs hold residuals and iteration counts for that).
#include <string_view>

namespace skewlab {

/// Outcome of a decomposition, in increasing priority when several apply:
/// ok < not_converged < singular < not_finite (see affineDecompose).
enum class DecomposeStatus {
  ok,             // factors satisfy their defining identities to working precision
  singular,       // the linear part is numerically rank-deficient; factors are finite, one valid choice
  not_finite,     // the input held a NaN or an infinity; factors are identity placeholders
  not_converged,  // an iteration hit its cap; factors are the last iterate (see the residuals)
};

/// The enumerator's name, e.g. "not_converged". Unknown values give "unknown".
std::string_view toString(DecomposeStatus status);

}  // namespace skewlab
