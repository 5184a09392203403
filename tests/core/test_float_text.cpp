// shortestDecimal (core/io/float_text.hpp): the text skewlab writes for a float. Invariants first
// (it reads back as the same float; one digit fewer does not), then against the standard library's
// shortest form (std::to_chars), the route it replaces where emscripten's libc++ has none.
#include <skewlab/io/float_text.hpp>

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <charconv>
#include <string>
#endif

namespace {

std::vector<float> sampleFloats() {
  std::vector<float> v = {0.0f, -0.0f, 0.1f, 0.2f, 1.0f / 3.0f, 38.0f, 126.04f, 1e-45f, 1.17549435e-38f,
                          std::numeric_limits<float>::max(), std::numeric_limits<float>::min(),
                          std::numeric_limits<float>::denorm_min(), 16777216.0f, 16777217.0f, 0.3f, 2.5f, -7.125f};
  // Powers of two (where the rounding interval is asymmetric) and their neighbours.
  for (int e = -149; e <= 127; ++e) {
    const float p = std::ldexp(1.0f, e);
    v.insert(v.end(), {p, std::nextafter(p, 0.0f), std::nextafter(p, 2 * p)});
  }
  std::mt19937 rng(20261218);
  for (int i = 0; i < 200000; ++i) {
    const std::uint32_t bits = static_cast<std::uint32_t>(rng());
    float f;
    std::memcpy(&f, &bits, sizeof f);  // std::bit_cast is not in emscripten 3.1.6's libc++
    if (std::isfinite(f)) v.push_back(f);
  }
  std::uniform_real_distribution<float> degrees(-360.0f, 360.0f);
  for (int i = 0; i < 50000; ++i) v.push_back(degrees(rng));
  return v;
}

int significantDigits(double d) {
  char buf[40];
  for (int n = 1; n <= 17; ++n) {
    std::snprintf(buf, sizeof buf, "%.*g", n, d);
    if (std::strtod(buf, nullptr) == d) return n;
  }
  return 17;
}

}  // namespace

TEST_CASE("shortestDecimal: reads back as the same float, and no shorter decimal does") {
  int checked = 0;
  for (const float f : sampleFloats()) {
    const double d = skewlab::shortestDecimal(f);
    REQUIRE(static_cast<float>(d) == f);
    REQUIRE(std::signbit(d) == std::signbit(f));
    const int n = significantDigits(d);
    if (n > 1) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.*g", n - 1, static_cast<double>(f));
      INFO("f = " << f << ", " << n << " digits");
      CHECK(std::strtof(buf, nullptr) != f);
    }
    ++checked;
  }
  MESSAGE(checked << " floats");
  CHECK(skewlab::shortestDecimal(0.1f) == 0.1);
  CHECK(skewlab::shortestDecimal(38.0f) == 38.0);
  CHECK(std::isnan(skewlab::shortestDecimal(std::numeric_limits<float>::quiet_NaN())));
  CHECK(skewlab::shortestDecimal(-std::numeric_limits<float>::infinity()) == -std::numeric_limits<double>::infinity());
}

#if !defined(__EMSCRIPTEN__)
TEST_CASE("shortestDecimal equals std::to_chars's shortest form (two routes to one decimal)") {
  int differ = 0;
  for (const float f : sampleFloats()) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    const double viaToChars = std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
    if (viaToChars != skewlab::shortestDecimal(f)) {
      if (++differ <= 5) MESSAGE("f = " << std::string(buf, r.ptr) << ": " << skewlab::shortestDecimal(f));
    }
  }
  CHECK(differ == 0);
}
#endif
