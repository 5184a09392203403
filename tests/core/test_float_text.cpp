// shortestDecimal (core/io/float_text.hpp): the decimal skewlab writes for a float. Invariants first
// (it reads back as the same float, with its sign), then the printf route (io/detail) against the
// standard library's std::to_chars, which it stands in for where emscripten's libc++ has none.
#include <skewlab/io/float_text.hpp>
#include "io/detail/shortest_decimal.hpp"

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
  // Powers of two (where the rounding interval is asymmetric), their neighbours, and integers past
  // 2^24 (where to_chars writes plain digits).
  for (int e = -149; e <= 127; ++e) {
    const float p = std::ldexp(1.0f, e);
    v.insert(v.end(), {p, -p, std::nextafter(p, 0.0f), std::nextafter(p, 2 * p)});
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
  for (int i = 0; i < 50000; ++i) v.push_back(degrees(rng) * 1e5f);
  return v;
}

}  // namespace

TEST_CASE("shortestDecimal and its printf route: read back as the same float, keep the sign") {
  int checked = 0;
  for (const float f : sampleFloats()) {
    for (const double d : {skewlab::shortestDecimal(f), skewlab::detail::shortestDecimalByPrintf(f)}) {
      INFO("f = " << f);
      REQUIRE(static_cast<float>(d) == f);
      REQUIRE(std::signbit(d) == std::signbit(f));
    }
    ++checked;
  }
  MESSAGE(checked << " floats");
  CHECK(skewlab::shortestDecimal(0.1f) == 0.1);
  CHECK(skewlab::shortestDecimal(38.0f) == 38.0);
  CHECK(skewlab::detail::shortestDecimalByPrintf(0.1f) == 0.1);
  CHECK(skewlab::detail::shortestDecimalByPrintf(67108872.0f) == 67108872.0);  // plain digits, not 6.710887e+07
  CHECK(std::isnan(skewlab::shortestDecimal(std::numeric_limits<float>::quiet_NaN())));
  CHECK(skewlab::shortestDecimal(-std::numeric_limits<float>::infinity()) == -std::numeric_limits<double>::infinity());
}

#if !defined(__EMSCRIPTEN__)
TEST_CASE("the printf route gives std::to_chars's decimal (two routes to one decimal, the web build uses it)") {
  int differ = 0, checked = 0;
  for (const float f : sampleFloats()) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    const double viaToChars = std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
    const double viaPrintf = skewlab::detail::shortestDecimalByPrintf(f);
    ++checked;
    if (viaToChars != viaPrintf || std::signbit(viaToChars) != std::signbit(viaPrintf)) {
      if (++differ <= 5) MESSAGE("f = " << std::string(buf, r.ptr) << ": printf route " << viaPrintf);
    }
  }
  MESSAGE(checked << " floats, " << differ << " differ");
  CHECK(differ == 0);
}
#endif
