// Printable names of DecomposeStatus.
#include "status.hpp"

namespace skewlab {

std::string_view toString(DecomposeStatus status) {
  switch (status) {
    case DecomposeStatus::ok: return "ok";
    case DecomposeStatus::singular: return "singular";
    case DecomposeStatus::not_finite: return "not_finite";
    case DecomposeStatus::not_converged: return "not_converged";
  }
  return "unknown";
}

}  // namespace skewlab
