#include "float_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skewlab {

double shortestDecimal(float f) {
  if (!std::isfinite(f)) return f;
  char buf[32];
  for (int digits = 1; digits < 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
    if (std::strtof(buf, nullptr) == f) return std::strtod(buf, nullptr);
  }
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
  return std::strtod(buf, nullptr);
}

}  // namespace skewlab
