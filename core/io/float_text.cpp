#include "float_text.hpp"

#include "detail/shortest_decimal.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#if !defined(__EMSCRIPTEN__)
#include <charconv>
#include <string>
#endif

namespace skewlab {

namespace detail {

double shortestDecimalByPrintf(float f) {
  const double v = f;
  if (!std::isfinite(v) || v == 0) return v;
  char buf[48];
  int digits = 9;
  double best = v;
  for (int n = 1; n <= 9; ++n) {
    std::snprintf(buf, sizeof buf, "%.*e", n - 1, std::fabs(v));
    const char* e = std::strchr(buf, 'e');
    const int exp10 = std::atoi(e + 1) - (n - 1);
    long long m = 0;
    for (const char* p = buf; p < e; ++p)
      if (*p >= '0' && *p <= '9') m = m * 10 + (*p - '0');
    const double unit = std::pow(10.0, exp10);
    bool found = false;
    for (const long long c : {m, m - 1, m + 1}) {
      if (c <= 0) continue;
      std::snprintf(buf, sizeof buf, "%s%llde%d", v < 0 ? "-" : "", c, exp10);
      if (std::strtof(buf, nullptr) != f) continue;
      const double d = std::strtod(buf, nullptr);
      // Closest wins; an exact tie (equal to within double rounding, 1e-6 of a unit in the last
      // digit) goes to the even last digit.
      const double diff = std::fabs(d - v) - std::fabs(best - v);
      if (!found || diff < -1e-6 * unit || (std::fabs(diff) <= 1e-6 * unit && c % 2 == 0)) best = d;
      found = true;
    }
    if (found) {
      digits = n;
      break;
    }
  }
  const double a = std::fabs(v);
  // Plain notation when it is no longer than d.ddde+XX: its digits are the integer itself.
  if (a >= 1 && std::floor(a) == a && std::floor(std::log10(a)) + 1 <= digits + (digits > 1) + 4) return v;
  return best;
}

}  // namespace detail

double shortestDecimal(float f) {
#if defined(__EMSCRIPTEN__)
  return detail::shortestDecimalByPrintf(f);
#else
  if (!std::isfinite(f)) return f;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
#endif
}

}  // namespace skewlab
